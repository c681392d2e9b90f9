/* p2geom segments — the line segments of a picture (p2_line_segments), as
 * text, JSON, or drawn over the picture in the colours of their vanishing
 * points (p2_vanishing_points). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "image_cli.h"
#include "image_io.h"
#include "photo_segments.h"

/* ---- the drawing ------------------------------------------------------ */

/* a saturated colour of hue h in [0, 1) */
static void hue(unsigned char rgb[3], double h)
{
    double r = fabs(h * 6.0 - 3.0) - 1.0, g = 2.0 - fabs(h * 6.0 - 2.0),
           b = 2.0 - fabs(h * 6.0 - 4.0);
    double c[3] = {r, g, b};
    for (int i = 0; i < 3; i++)
        rgb[i] = (unsigned char)lround(255.0 * fmin(fmax(c[i], 0.0), 1.0));
}

/* the labels of the segments by vanishing point (p2_vanishing_points,
 * four at most, 1.5 pixels, seed 1): the number found, or -1 when the
 * search fails (too few segments included) */
static int families(int *labels, const double *seg, size_t n)
{
    if (n < 2)
        return -1;
    double *s4 = malloc(n * 4 * sizeof *s4);
    if (!s4)
        return -1;
    for (size_t i = 0; i < n; i++)
        memcpy(s4 + 4 * i, seg + 6 * i, 4 * sizeof *s4);
    p2_vp_options opt;
    memset(&opt, 0, sizeof opt);
    opt.size = sizeof opt;
    opt.seed = 1;
    size_t count = 0;
    p2_vec3 vps[P2_VP_MAX];
    int rc = p2_vanishing_points(&count, vps, labels, n, s4, 4, 1.5, &opt);
    free(s4);
    return rc == P2_OK ? (int)count : -1;
}

/* the grey picture at half its contrast, and each segment in the colour
 * of its vanishing point (red, green, blue, yellow; white for none), or,
 * when none is found, of its direction (a hue per direction modulo 180
 * degrees); the number of vanishing points in *nvp (-1: none found) */
static int draw(const char *path, const p2_image *g, const double *seg, size_t n, int *nvp)
{
    static const unsigned char palette[5][3] = {
        {230, 40, 40}, {40, 200, 60}, {50, 110, 255}, {240, 210, 30}, {255, 255, 255}};
    p2_image out = image_alloc(g->width, g->height, 3, P2_SAMPLE_U8);
    int *labels = malloc((n ? n : 1) * sizeof *labels);
    if (!out.data || !labels) {
        free(out.data);
        free(labels);
        fprintf(stderr, "p2geom segments: out of memory\n");
        return CLI_FAIL;
    }
    *nvp = families(labels, seg, n);
    for (size_t y = 0; y < g->height; y++) {
        const char *row = (const char *)g->data + y * g->stride;
        unsigned char *o = (unsigned char *)out.data + y * out.stride;
        for (size_t x = 0; x < g->width; x++) {
            double v = g->type == P2_SAMPLE_U8 ? ((const unsigned char *)row)[x] / 255.0
                     : g->type == P2_SAMPLE_U16 ? ((const uint16_t *)(const void *)row)[x] / 65535.0
                     : ((const float *)(const void *)row)[x];
            unsigned char c = (unsigned char)lround(64.0 + 127.0 * fmin(fmax(v, 0.0), 1.0));
            o[3 * x] = o[3 * x + 1] = o[3 * x + 2] = c;
        }
    }
    for (size_t i = 0; i < n; i++) {
        const double *s = seg + 6 * i;
        unsigned char rgb[3];
        if (*nvp > 0) {
            int l = labels[i] >= 0 && labels[i] < 4 ? labels[i] : 4;
            memcpy(rgb, palette[l], 3);
        } else {
            double a = atan2(s[3] - s[1], s[2] - s[0]);
            a = fmod(a + 2.0 * 3.14159265358979323846, 3.14159265358979323846);
            hue(rgb, a / 3.14159265358979323846);
        }
        image_draw_segment(&out, s, rgb);
    }
    int status = image_write(path, &out);
    free(out.data);
    free(labels);
    return status;
}

/* ---- the command ------------------------------------------------------ */

static void print_text(const double *seg, size_t n)
{
    for (size_t i = 0; i < n && cli_stdout_ok(); i++) {
        const double *s = seg + 6 * i;
        printf("%.10g %.10g %.10g %.10g %.10g %.10g\n", s[0], s[1], s[2], s[3], s[4], s[5]);
    }
}

static void print_json(const char *in, const p2_image *im, const double *seg, size_t n)
{
    printf("{\"image\": ");
    cli_json_string(in);
    printf(", \"width\": %zu, \"height\": %zu, \"count\": %zu,\n"
           " \"columns\": [\"x1\", \"y1\", \"x2\", \"y2\", \"width\", \"log_nfa\"],\n"
           " \"segments\": [", im->width, im->height, n);
    for (size_t i = 0; i < n && cli_stdout_ok(); i++) {
        printf(i ? ",\n  " : "\n  ");
        cli_json_vec(seg + 6 * i, 6);
    }
    printf("]}\n");
}

int cmd_segments(int argc, char **argv)
{
    const char *draw_arg = NULL;
    double scale = 0.8, log_eps = 0.0;
    int json = 0, n;
    char **operands;
    const struct cli_option opts[] = {
        CLI_STRING("--draw", &draw_arg, "OUT",
                   "draw the segments over the picture into OUT (PNG, JPEG, PPM), coloured by vanishing point"),
        CLI_NUMBER("--scale", &scale, "S", "resample the picture by S in [1/256, 1] first (default 0.8)"),
        CLI_NUMBER("--log-eps", &log_eps, "E",
                   "keep segments with -log10 NFA > E: 10^-E false detections in noise (default 0)"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("segments", "IN",
        "The line segments of the picture IN (PNG, PGM or PPM; colour read as its\n"
        "grey) by the LSD method: one line per segment, x1 y1 x2 y2 width and\n"
        "-log10 NFA, pixel centres on integer coordinates; no false detection\n"
        "expected in noise.",
        opts, 1, 1);
    int status = cli_parse(&spec, argc, argv, &operands, &n);
    if (status != CLI_CONTINUE)
        return status;
    if (!(scale >= 1.0 / 256.0 && scale <= 1.0))
        return cli_usage_error("segments", "--scale %g: needs 1/256 <= S <= 1", scale);
    if (!isfinite(log_eps))
        return cli_usage_error("segments", "--log-eps: needs a finite number");
    p2_image im, g;
    if ((status = image_read(&im, operands[0])) != 0)
        return status;
    int own = photo_grey(&g, &im);
    if (own < 0) {
        free(im.data);
        fprintf(stderr, "p2geom segments: out of memory\n");
        return CLI_FAIL;
    }
    p2_segments_options opt = {sizeof opt, scale, log_eps};
    size_t count = 0, cap = g.width * g.height / 256 + 256;
    double *seg = NULL;
    int rc = P2_ERANGE;
    for (int pass = 0; pass < 2 && rc == P2_ERANGE; pass++) {
        free(seg);
        seg = malloc(cap * 6 * sizeof *seg);
        rc = seg ? p2_line_segments(seg, &count, cap, &g, &opt, NULL, 0) : P2_ENOMEM;
        cap = count;
    }
    if (rc != P2_OK) {
        status = cli_fail_in("segments", "p2_line_segments", rc);
    } else {
        if (json)
            print_json(operands[0], &g, seg, count);
        else if (!draw_arg)
            print_text(seg, count);
        if (draw_arg) {
            int nvp = -1;
            status = draw(draw_arg, &g, seg, count, &nvp);
            if (status == CLI_OK && !json)
                printf("%s: %zu segments, %d vanishing points\n", draw_arg, count,
                       nvp > 0 ? nvp : 0);
        }
    }
    free(seg);
    if (own)
        free(g.data);
    free(im.data);
    return status;
}
