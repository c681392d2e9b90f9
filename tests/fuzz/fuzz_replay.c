/*
 * fuzz_replay.c — runs the committed corpus through the fuzz engine
 * without libFuzzer, so that any compiler's `meson test` replays it:
 *
 *     fuzz_replay CORPUS_DIR
 *
 * Every file of CORPUS_DIR/p2_name/ is one input of p2_name.  A directory
 * named for no function of the table fails (a renamed function must take
 * its corpus along).
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_engine.h"

void fz_run(const fz_func *f, const uint8_t *data, size_t size);
const fz_func *fz_find(const char *name);

static int replay_file(const fz_func *f, const char *path)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return 0;
    static uint8_t buf[1 << 16];
    size_t n = fread(buf, 1, sizeof buf, fp);
    fclose(fp);
    fz_run(f, buf, n);
    return 1;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
        return 2;
    }
    DIR *top = opendir(argv[1]);
    if (!top) {
        perror(argv[1]);
        return 2;
    }
    size_t inputs = 0, funcs = 0;
    int bad = 0;
    struct dirent *e;
    while ((e = readdir(top))) {
        if (e->d_name[0] == '.')
            continue;
        const fz_func *f = fz_find(e->d_name);
        if (!f) {
            fprintf(stderr, "fuzz_replay: %s/%s: no such function\n", argv[1], e->d_name);
            bad = 1;
            continue;
        }
        char dir[4096];
        snprintf(dir, sizeof dir, "%s/%s", argv[1], e->d_name);
        DIR *d = opendir(dir);
        if (!d)
            continue;
        struct dirent *g;
        funcs++;
        while ((g = readdir(d))) {
            if (g->d_name[0] == '.')
                continue;
            char path[8192];
            snprintf(path, sizeof path, "%s/%s", dir, g->d_name);
            inputs += (size_t)replay_file(f, path);
        }
        closedir(d);
    }
    closedir(top);
    printf("%zu inputs of %zu functions replayed, %zu functions in the table\n",
           inputs, funcs, fz_nfuncs);
    return bad;
}
