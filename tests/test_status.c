/* test_status.c — p2_strerror, p2_status_rule and p2_version. */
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

/* the rule of a code of a function: its page's ERRORS entry, as text */
static void test_status_rule(void)
{
    CU_ASSERT_STRING_EQUAL(p2_status_rule("p2_join", P2_EINVAL),
                           "A pointer is NULL, or tol is negative, NaN or infinite.");
    CU_ASSERT_STRING_EQUAL(p2_status_rule("p2_join", P2_ENONFINITE),
                           "A coordinate of an input is NaN or infinite.");
    /* a shared page, scoped entries: each function its own part */
    CU_ASSERT_STRING_EQUAL(p2_status_rule("p2_point_normalize", P2_EIDEAL),
                           "x is ideal, or so nearly ideal (with a tiny tol) that x1/x3 or "
                           "x2/x3 overflows.");
    CU_ASSERT_STRING_EQUAL(p2_status_rule("p2_line_normalize", P2_EIDEAL),
                           "l is the line at infinity, or its normalised c overflows.");
    CU_ASSERT_PTR_NULL(p2_status_rule("p2_point_is_ideal", P2_EIDEAL));
    CU_ASSERT_STRING_EQUAL(p2_status_rule("p2_robust_work_size", P2_ENONFINITE),
                           "An entry of opt->quality is NaN or infinite.");
    /* the ends of the sorted table and the new function */
    CU_ASSERT_PTR_NOT_NULL(p2_status_rule("p2_affine_compose", P2_EINVAL));
    CU_ASSERT_PTR_NOT_NULL(p2_status_rule("p2_warp_fit", P2_EINVAL));
    CU_ASSERT_STRING_EQUAL(p2_status_rule("p2_homography_natural", P2_EDEGENERATE),
                           "h is the zero matrix, which is no homography.");
    /* no rule: success, a code the function does not return, an unknown
     * function, a prefix of a name, NULL */
    CU_ASSERT_PTR_NULL(p2_status_rule("p2_join", P2_OK));
    CU_ASSERT_PTR_NULL(p2_status_rule("p2_join", P2_ENOMEM));
    CU_ASSERT_PTR_NULL(p2_status_rule("p2_join", 12345));
    CU_ASSERT_PTR_NULL(p2_status_rule("p2_no_such_function", P2_EINVAL));
    CU_ASSERT_PTR_NULL(p2_status_rule("p2_joi", P2_EINVAL));
    CU_ASSERT_PTR_NULL(p2_status_rule("", P2_EINVAL));
    CU_ASSERT_PTR_NULL(p2_status_rule(NULL, P2_EINVAL));
    CU_ASSERT_PTR_NULL(p2_status_rule("p2_strerror", P2_EINVAL));
    /* every code of a function that returns them all ends in a full stop */
    const int codes[] = {P2_EINVAL, P2_ENONFINITE, P2_EDEGENERATE, P2_ENOMEM, P2_ERANGE};
    for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++) {
        const char *r = p2_status_rule("p2_vanishing_point_fit", codes[i]);
        CU_ASSERT_PTR_NOT_NULL_FATAL(r);
        CU_ASSERT(strlen(r) > 10 && r[strlen(r) - 1] == '.');
        /* static storage: the same pointer each time */
        CU_ASSERT(r == p2_status_rule("p2_vanishing_point_fit", codes[i]));
    }
}

static CU_TestInfo tests[] = {
    {"status_rule: the man page's rule of each code", test_status_rule},
    {"strerror names every code distinctly", test_strerror_every_code},
    {"version string matches the macros", test_version_matches_macros},
    CU_TEST_INFO_NULL,
};

CU_SuiteInfo suite_status = {"status", NULL, NULL, NULL, NULL, tests};
