#include "testutil.h"
static CU_TestInfo tests[] = {CU_TEST_INFO_NULL};
CU_SuiteInfo suite_invariant = {"invariant", NULL, NULL, NULL, NULL, tests};
