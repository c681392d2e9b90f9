/*
 * fuzz_main.c — the libFuzzer entry points over the generated table.
 *
 * P2FUZZ_FUNC=p2_name restricts the target to one function, and the whole
 * input is then its arguments (the layout of corpus/p2_name/); without it
 * the first two bytes choose the function.  P2FUZZ_LIST=1 prints the
 * functions of the table and exits.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_engine.h"

void fz_run(const fz_func *f, const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const fz_func *only;

const fz_func *fz_find(const char *name);

const fz_func *fz_find(const char *name)
{
    for (size_t i = 0; i < fz_nfuncs; i++)
        if (strcmp(fz_funcs[i].name, name) == 0)
            return &fz_funcs[i];
    return NULL;
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    if (getenv("P2FUZZ_LIST")) {
        for (size_t i = 0; i < fz_nfuncs; i++)
            printf("%s\n", fz_funcs[i].name);
        exit(0);
    }
    const char *name = getenv("P2FUZZ_FUNC");
    if (name && *name) {
        only = fz_find(name);
        if (!only) {
            fprintf(stderr, "p2fuzz: P2FUZZ_FUNC=%s is not in the table\n", name);
            exit(2);
        }
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (only) {
        fz_run(only, data, size);
        return 0;
    }
    if (size < 2)
        return 0;
    fz_run(&fz_funcs[(data[0] | (size_t)data[1] << 8) % fz_nfuncs], data + 2, size - 2);
    return 0;
}
