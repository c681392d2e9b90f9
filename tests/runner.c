/*
 * runner.c — the CUnit runner.  `runner` runs every suite; `runner NAME…`
 * runs the named suites (meson registers one test per suite).
 */
#include <stdio.h>
#include <string.h>
#include <CUnit/Basic.h>

/* the list of suites: tests/suites.def, or another list for another runner */
#ifndef P2_SUITES_DEF
#define P2_SUITES_DEF "suites.def"
#endif

#define P2_SUITE(name) extern CU_SuiteInfo suite_##name;
#include P2_SUITES_DEF
#undef P2_SUITE

static CU_SuiteInfo *all_suites[] = {
#define P2_SUITE(name) &suite_##name,
#include P2_SUITES_DEF
#undef P2_SUITE
};

#define N_SUITES (sizeof all_suites / sizeof all_suites[0])

static int wanted(const char *name, int argc, char **argv)
{
    if (argc < 2)
        return 1;
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], name) == 0)
            return 1;
    return 0;
}

int main(int argc, char **argv)
{
    if (CU_initialize_registry() != CUE_SUCCESS)
        return 2;
    size_t registered = 0;
    for (size_t i = 0; i < N_SUITES; i++) {
        if (!wanted(all_suites[i]->pName, argc, argv))
            continue;
        CU_SuiteInfo one[2] = {*all_suites[i], CU_SUITE_INFO_NULL};
        if (CU_register_suites(one) != CUE_SUCCESS) {
            fprintf(stderr, "cannot register suite %s\n", all_suites[i]->pName);
            CU_cleanup_registry();
            return 2;
        }
        registered++;
    }
    if (registered == 0) {
        fprintf(stderr, "no such suite\n");
        CU_cleanup_registry();
        return 2;
    }
    CU_basic_set_mode(CU_BRM_VERBOSE);
    CU_basic_run_tests();
    unsigned failed = CU_get_number_of_failures() + CU_get_number_of_tests_failed();
    unsigned ran = CU_get_number_of_tests_run();
    CU_cleanup_registry();
    if (ran == 0) {
        fprintf(stderr, "no test ran\n");
        return 2;
    }
    return failed ? 1 : 0;
}
