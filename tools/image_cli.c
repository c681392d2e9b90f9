/* image_cli.c — option values and the file-to-file warp of the image
 * subcommands. */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "image_cli.h"
#include "image_io.h"
#include "readpts.h"

int parse_list(double *out, size_t n, const char *s)
{
    size_t len = strlen(s);
    char *copy = malloc(len + 1);
    if (!copy)
        return 1;
    memcpy(copy, s, len + 1);
    size_t k = 0;
    int bad = 0;
    char *p = copy;
    for (;;) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        if (k == n || parse_number(&out[k], p) != 0) {
            bad = 1;
            break;
        }
        k++;
        if (!comma)
            break;
        p = comma + 1;
    }
    free(copy);
    return bad || k != n;
}

int parse_size(size_t size[2], const char *s)
{
    char *end;
    unsigned long w = strtoul(s, &end, 10);
    if (end == s || (*end != 'x' && *end != 'X'))
        return 1;
    const char *t = end + 1;
    unsigned long h = strtoul(t, &end, 10);
    if (end == t || *end != '\0' || w < 1 || h < 1 || w > (1ul << 30) || h > (1ul << 30)
        || s[0] == '-' || t[0] == '-')
        return 1;
    size[0] = w;
    size[1] = h;
    return 0;
}

const char *const image_cli_interp_names[] = {"nearest", "bilinear", "bicubic", NULL};
const int image_cli_interp[] = {P2_INTERP_NEAREST, P2_INTERP_BILINEAR, P2_INTERP_BICUBIC};

int warp_image(p2_image *dst, const char *cmd, const p2_image *src, const p2_mat3 *h,
               const size_t size[2], int interp)
{
    p2_image d = image_alloc(size[0], size[1], src->channels, src->type);
    if (!d.data) {
        fprintf(stderr, "p2geom %s: out of memory\n", cmd);
        return CLI_FAIL;
    }
    p2_warp_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    o.interpolation = interp;
    int rc = p2_warp(&d, src, h, &o);
    if (rc != P2_OK) {
        free(d.data);
        return cli_fail(cmd, rc);
    }
    *dst = d;
    return CLI_OK;
}

int warp_file(const char *cmd, const char *in, const char *out, const p2_mat3 *h,
              size_t size[2], int interp)
{
    p2_image src, dst;
    int rc = image_read(&src, in);
    if (rc != 0)
        return rc;
    if (!size[0] || !size[1]) {
        size[0] = src.width;
        size[1] = src.height;
    }
    rc = warp_image(&dst, cmd, &src, h, size, interp);
    free(src.data);
    if (rc != CLI_OK)
        return rc;
    rc = image_write(out, &dst);
    free(dst.data);
    return rc;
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
