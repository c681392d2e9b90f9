#include "testutil.h"
static CU_TestInfo tests[] = {CU_TEST_INFO_NULL};
CU_SuiteInfo suite_p1 = {"p1", NULL, NULL, NULL, NULL, tests};
