#include "testutil.h"
static CU_TestInfo tests[] = {CU_TEST_INFO_NULL};
CU_SuiteInfo suite_decompose = {"decompose", NULL, NULL, NULL, NULL, tests};
