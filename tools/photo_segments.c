/* photo_segments.c — a picture's line segments, as rows of four, for the
 * automatic rectification of the CLI. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "photo_segments.h"

int photo_grey(p2_image *g, const p2_image *im)
{
    if (im->channels == 1) {
        *g = *im;
        return 0;
    }
    p2_image f = {im->width, im->height, im->width * sizeof(float), 1, P2_SAMPLE_F32, NULL};
    f.data = calloc(im->height ? im->height : 1, f.stride ? f.stride : 1);
    if (!f.data)
        return -1;
    const double full = im->type == P2_SAMPLE_U16 ? 65535.0 : 255.0;
    for (size_t y = 0; y < im->height; y++) {
        const char *row = (const char *)im->data + y * im->stride;
        float *out = (float *)(void *)((char *)f.data + y * f.stride);
        for (size_t x = 0; x < im->width; x++) {
            double v[4] = {0, 0, 0, 0};
            for (int c = 0; c < im->channels && c < 4; c++) {
                size_t k = x * (size_t)im->channels + (size_t)c;
                v[c] = im->type == P2_SAMPLE_U16 ? ((const uint16_t *)(const void *)row)[k]
                                                 : ((const unsigned char *)row)[k];
            }
            double lum = im->channels <= 2 ? v[0] : 0.299 * v[0] + 0.587 * v[1] + 0.114 * v[2];
            out[x] = (float)(lum / full);
        }
    }
    *g = f;
    return 1;
}

int photo_segments(double **seg, size_t *n, const char *cmd, const p2_image *im)
{
    p2_image g;
    int own = photo_grey(&g, im);
    if (own < 0) {
        fprintf(stderr, "p2geom %s: out of memory\n", cmd);
        return CLI_FAIL;
    }
    size_t cap = 4096, count = 0;
    double *rows = NULL;
    int rc;
    for (;;) {
        double *r = realloc(rows, cap * 6 * sizeof *rows);
        if (!r) {
            rc = P2_ENOMEM;
            break;
        }
        rows = r;
        rc = p2_line_segments(rows, &count, cap, &g, NULL, NULL, 0);
        if (rc != P2_ERANGE || count <= cap)
            break;
        cap = count; /* P2_ERANGE says how many there are */
    }
    if (own)
        free(g.data);
    if (rc != P2_OK) {
        free(rows);
        return cli_fail(cmd, rc);
    }
    /* rows of six to rows of four, in place */
    for (size_t i = 0; i < count; i++)
        memmove(rows + 4 * i, rows + 6 * i, 4 * sizeof *rows);
    *seg = rows;
    *n = count;
    return CLI_OK;
}
