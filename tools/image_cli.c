/* image_cli.c — option values and the file-to-file warp of the image
 * subcommands. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "image_cli.h"
#include "image_io.h"
#include "readpts.h"

int parse_list(double *out, size_t n, const char *s)
{
    size_t k = 0;
    return cli_numbers(out, n, &k, s) != 0 || k != n;
}

int parse_size(size_t size[2], const char *s)
{
    unsigned long long w, h;
    const char *x = strpbrk(s, "xX");
    if (!x || (size_t)(x - s) >= 32)
        return 1;
    char wtext[32];
    memcpy(wtext, s, (size_t)(x - s));
    wtext[x - s] = '\0';
    if (cli_unsigned(&w, wtext, 1ull << 30) != 0 || cli_unsigned(&h, x + 1, 1ull << 30) != 0
        || w < 1 || h < 1 || strpbrk(x + 1, "xX"))
        return 1;
    size[0] = (size_t)w;
    size[1] = (size_t)h;
    return 0;
}

const char *const image_cli_interp_names[] = {"nearest", "bilinear", "bicubic", NULL};
const int image_cli_interp[] = {P2_INTERP_NEAREST, P2_INTERP_BILINEAR, P2_INTERP_BICUBIC};

const char *const image_cli_border_names[] = {"constant", "replicate", "transparent", NULL};
const int image_cli_border[] = {P2_BORDER_CONSTANT, P2_BORDER_REPLICATE,
                                P2_BORDER_TRANSPARENT};

int image_cli_check(struct image_cli_options *io, const char *cmd)
{
    io->max_pixels = IMAGE_MAX_PIXELS;
    io->quality = 0;
    io->n_fill = 0;
    if (io->fill_arg) {
        if (cli_numbers(io->fill, 4, &io->n_fill, io->fill_arg) != 0 || io->n_fill == 0)
            return cli_usage_error(cmd, "--fill '%s': needs 1 to 4 finite numbers (one, or one "
                                        "per channel), separated by commas", io->fill_arg);
        if (image_cli_border[io->border] != P2_BORDER_CONSTANT)
            return cli_usage_error(cmd, "--fill applies to --border constant only");
    }
    unsigned long long v;
    if (io->max_pixels_arg) {
        if (cli_unsigned(&v, io->max_pixels_arg, (unsigned long long)SIZE_MAX / 8) != 0
            || v == 0)
            return cli_usage_error(cmd, "--max-pixels '%s': needs a whole number from 1 to "
                                        "%zu", io->max_pixels_arg, SIZE_MAX / 8);
        io->max_pixels = (size_t)v;
    }
    if (io->quality_arg) {
        if (cli_unsigned(&v, io->quality_arg, 100) != 0 || v == 0)
            return cli_usage_error(cmd, "--quality '%s': needs a whole number from 1 to 100",
                                   io->quality_arg);
        io->quality = (int)v;
    }
    return CLI_CONTINUE;
}

int image_cli_check_size(const char *cmd, const char *what, const size_t size[2],
                         size_t max_pixels)
{
    if (image_size_ok(size[0], size[1], max_pixels) == 0)
        return 0;
    return cli_usage_error(cmd, "%s: %zux%zu is more pixels than the limit of %zu "
                                "(--max-pixels raises it)", what, size[0], size[1], max_pixels);
}

/* the fill against src: a count of 1 or its channels, each value a sample
 * of its type; CLI_CONTINUE or CLI_USAGE */
static int check_fill(double fill[4], const char *cmd, const p2_image *src,
                      const struct image_cli_options *io)
{
    size_t c = (size_t)src->channels;
    double top = src->type == P2_SAMPLE_U16 ? 65535 : src->type == P2_SAMPLE_U8 ? 255 : 1;
    for (size_t k = 0; k < 4; k++)
        fill[k] = 0;
    if (!io || io->n_fill == 0)
        return CLI_CONTINUE;
    if (io->n_fill != 1 && io->n_fill != c)
        return cli_usage_error(cmd, "--fill '%s': %zu %s, but the picture has %zu %s",
                               io->fill_arg, io->n_fill, cli_noun(io->n_fill, "value", "values"),
                               c, cli_noun(c, "channel", "channels"));
    for (size_t k = 0; k < c; k++) {
        double v = io->fill[io->n_fill == 1 ? 0 : k];
        if (!(v >= 0 && v <= top))
            return cli_usage_error(cmd, "--fill '%s': %g is not a sample of the picture "
                                        "(0 to %g)", io->fill_arg, v, top);
        fill[k] = v;
    }
    return CLI_CONTINUE;
}

int warp_image_io(p2_image *dst, const char *cmd, const p2_image *src, const p2_mat3 *h,
                  const size_t size[2], int interp, const struct image_cli_options *io)
{
    p2_warp_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    o.interpolation = interp;
    o.border = io ? image_cli_border[io->border] : P2_BORDER_CONSTANT;
    if (check_fill(o.fill, cmd, src, io) != CLI_CONTINUE)
        return CLI_USAGE;
    p2_image d = image_alloc(size[0], size[1], src->channels, src->type);
    if (!d.data) {
        fprintf(stderr, "p2geom %s: out of memory for a %zux%zu picture\n", cmd, size[0],
                size[1]);
        return CLI_FAIL;
    }
    int rc = p2_warp(&d, src, h, &o);
    if (rc != P2_OK) {
        free(d.data);
        return cli_explain(cmd, rc == P2_EDEGENERATE ? "H is singular: it has no inverse "
                                                          "to map the output back into the input"
                                   : rc == P2_ENONFINITE ? "H has an entry that is not finite"
                                   : rc == P2_ENOMEM     ? "out of memory in the warp"
                                                         : "the warp refused its arguments",
                              rc);
    }
    *dst = d;
    return CLI_OK;
}

int warp_image(p2_image *dst, const char *cmd, const p2_image *src, const p2_mat3 *h,
               const size_t size[2], int interp)
{
    return warp_image_io(dst, cmd, src, h, size, interp, NULL);
}

int warp_file_io(const char *cmd, const char *in, const char *out, const p2_mat3 *h,
                 size_t size[2], int interp, const struct image_cli_options *io)
{
    size_t max_pixels = io ? io->max_pixels : IMAGE_MAX_PIXELS;
    if (size[0] && size[1] && image_cli_check_size(cmd, "the output", size, max_pixels) != 0)
        return CLI_USAGE;
    p2_image src, dst;
    if (image_write_name_ok(out) != 0)
        return CLI_USAGE;
    int rc = image_read_max(&src, in, max_pixels);
    if (rc != 0)
        return rc;
    if (!size[0] || !size[1]) {
        size[0] = src.width;
        size[1] = src.height;
    }
    rc = warp_image_io(&dst, cmd, &src, h, size, interp, io);
    free(src.data);
    if (rc != CLI_OK)
        return rc;
    rc = image_write_q(out, &dst, io ? io->quality : 0);
    free(dst.data);
    return rc;
}

int warp_file(const char *cmd, const char *in, const char *out, const p2_mat3 *h,
              size_t size[2], int interp)
{
    return warp_file_io(cmd, in, out, h, size, interp, NULL);
}

void image_cli_report(const char *out, const size_t size[2], const p2_mat3 *h, int json)
{
    if (!json) {
        printf("%s: %zux%zu\n", out, size[0], size[1]);
        return;
    }
    printf("{\"output\": ");
    cli_json_string(out);
    printf(", \"width\": %zu, \"height\": %zu", size[0], size[1]);
    if (h) {
        printf(", \"h\": ");
        cli_json_mat3(h);
    }
    printf("}\n");
}

void image_draw_segment(p2_image *im, const double *s, const unsigned char rgb[3])
{
    double dx = s[2] - s[0], dy = s[3] - s[1];
    double steps = fmax(1.0, ceil(fmax(fabs(dx), fabs(dy))));
    for (double i = 0; i <= steps; i++)
        for (int t = 0; t < 2; t++) {
            double x = s[0] + dx * i / steps + (fabs(dx) >= fabs(dy) ? 0 : t);
            double y = s[1] + dy * i / steps + (fabs(dx) >= fabs(dy) ? t : 0);
            long ix = lround(x), iy = lround(y);
            if (ix >= 0 && iy >= 0 && (size_t)ix < im->width && (size_t)iy < im->height)
                memcpy((unsigned char *)im->data + (size_t)iy * im->stride + 3 * (size_t)ix, rgb, 3);
        }
}
