/* test_status.c — p2_strerror and p2_version. */
#include <stdio.h>
#include <string.h>

#include "testutil.h"

static void test_strerror_every_code(void)
{
    const int codes[] = {P2_OK, P2_EINVAL, P2_ENONFINITE, P2_EDEGENERATE,
                         P2_EIDEAL, P2_ENOCONV, P2_ENOMEM, P2_ERANGE};
    const char *unknown = p2_strerror(12345);
    CU_ASSERT_PTR_NOT_NULL_FATAL(unknown);
    for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++) {
        const char *s = p2_strerror(codes[i]);
        CU_ASSERT_PTR_NOT_NULL_FATAL(s);
        CU_ASSERT(strlen(s) > 0);
        CU_ASSERT(strcmp(s, unknown) != 0);
        for (size_t j = 0; j < i; j++)
            CU_ASSERT(strcmp(s, p2_strerror(codes[j])) != 0);
    }
}

static void test_version_matches_macros(void)
{
    char want[32];
    snprintf(want, sizeof want, "%d.%d.%d", P2_VERSION_MAJOR, P2_VERSION_MINOR,
             P2_VERSION_MICRO);
    CU_ASSERT_STRING_EQUAL(p2_version(), want);
    CU_ASSERT_STRING_EQUAL(p2_version(), P2_VERSION_STRING);
}

static CU_TestInfo tests[] = {
    {"strerror names every code distinctly", test_strerror_every_code},
    {"version string matches the macros", test_version_matches_macros},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_status = {"status", NULL, NULL, NULL, NULL, tests};
