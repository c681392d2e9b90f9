/* demo_auto.c — the README's picture of the automatic pipeline: the demo's
 * facade photographed through a pinhole camera (square pixels, principal
 * point at the centre), its line segments coloured by family, and the
 * frontal view p2_rectify_auto finds with no corners, written as
 * DIR/auto_photo, DIR/auto_segments and DIR/auto_frontal (.png, or .ppm
 * without libpng).  Nothing is random: the same pictures on every run. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "image_cli.h"
#include "image_io.h"
#include "photo_segments.h"

#define PW 640
#define PH 480
#define PI 3.14159265358979323846

/* the photo H = K [e1 e2 t] of the fw x fh facade: focal f, the plane's
 * normal tilted by tilt toward azimuth phi, the facade's centre on the
 * optical axis at the distance that makes it `fill` of the width */
static void camera(p2_mat3 *h, double f, double tilt, double phi, double fw, double fh,
                   double fill)
{
    double m[3] = {sin(tilt) * cos(phi), sin(tilt) * sin(phi), cos(tilt)};
    double e1[3] = {1.0 - m[0] * m[0], -m[0] * m[1], -m[0] * m[2]}, e2[3];
    double k = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (int j = 0; j < 3; j++)
        e1[j] /= k;
    e2[0] = m[1] * e1[2] - m[2] * e1[1];
    e2[1] = m[2] * e1[0] - m[0] * e1[2];
    e2[2] = m[0] * e1[1] - m[1] * e1[0];
    double d = f * fw / (fill * PW), t[3];
    for (int j = 0; j < 3; j++)
        t[j] = (j == 2 ? d : 0.0) - 0.5 * fw * e1[j] - 0.5 * fh * e2[j];
    const double px = 0.5 * (PW - 1), py = 0.5 * (PH - 1);
    const double *col[3] = {e1, e2, t};
    for (int j = 0; j < 3; j++) {
        h->m[0][j] = f * col[j][0] + px * col[j][2];
        h->m[1][j] = f * col[j][1] + py * col[j][2];
        h->m[2][j] = col[j][2];
    }
}

/* a sky over a pavement, as in the first demo */
static void background(p2_image *im)
{
    for (size_t y = 0; y < im->height; y++)
        for (size_t x = 0; x < im->width; x++) {
            unsigned char *q = (unsigned char *)im->data + y * im->stride + 3 * x;
            if (y < 330) {
                q[0] = (unsigned char)(150 + y / 6);
                q[1] = (unsigned char)(190 + y / 10);
                q[2] = 235;
            } else {
                q[0] = q[1] = q[2] = 128;
            }
        }
}

int demo_auto(const char *dir, const p2_image *facade)
{
    p2_image photo = image_alloc(PW, PH, 3, P2_SAMPLE_U8);
    p2_image drawn = image_alloc(PW, PH, 3, P2_SAMPLE_U8), front = {0, 0, 0, 0, 0, NULL};
    double *seg = NULL;
    int *lab = NULL;
    int rc = CLI_FAIL;
    if (!photo.data || !drawn.data) {
        fprintf(stderr, "p2geom demo: out of memory\n");
        goto done;
    }
    /* the photo: f = 1.1 w, the facade turned 40 degrees, seen from below
     * and from the left */
    background(&photo);
    p2_mat3 hp;
    camera(&hp, 1.1 * PW, 40 * PI / 180, 2.6, (double)facade->width, (double)facade->height, 0.6);
    p2_warp_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    o.interpolation = P2_INTERP_BICUBIC;
    o.border = P2_BORDER_TRANSPARENT;
    int st = p2_warp(&photo, facade, &hp, &o);
    if (st != P2_OK) {
        rc = cli_fail_in("demo", "p2_warp", st);
        goto done;
    }
    size_t n = 0;
    rc = photo_segments(&seg, &n, "demo", &photo);
    if (rc != CLI_OK)
        goto done;
    lab = malloc((n ? n : 1) * sizeof *lab);
    if (!lab) {
        fprintf(stderr, "p2geom demo: out of memory\n");
        rc = CLI_FAIL;
        goto done;
    }
    p2_mat3 h;
    size_t size[2];
    const size_t isz[2] = {PW, PH};
    p2_rectify_auto_info info;
    memset(&info, 0, sizeof info);
    info.size = sizeof info;
    st = p2_rectify_auto(&h, size, &info, lab, n, seg, isz, NULL);
    if (st != P2_OK) {
        rc = cli_fail_in("demo", "p2_rectify_auto", st);
        goto done;
    }
    printf("auto: %zu segments, families of %zu and %zu, %s, focal %.1f (drawn with %.1f) "
           "-> %zux%zu\n", n, info.support[0], info.support[1],
           info.level == P2_RECTIFY_METRIC ? "metric" : "affine", info.focal, 1.1 * PW,
           size[0], size[1]);
    /* the segments over the photo at half contrast: the vertical family
     * red, the other blue, the rest green */
    for (size_t y = 0; y < PH; y++)
        for (size_t x = 0; x < PW; x++) {
            const unsigned char *p = (unsigned char *)photo.data + y * photo.stride + 3 * x;
            unsigned char *q = (unsigned char *)drawn.data + y * drawn.stride + 3 * x;
            unsigned g = (unsigned)(64 + (299 * p[0] + 587 * p[1] + 114 * p[2]) / 2000);
            q[0] = q[1] = q[2] = (unsigned char)g;
        }
    static const unsigned char colour[3][3] = {{230, 40, 40}, {40, 90, 240}, {60, 200, 60}};
    for (int pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < n; i++)
            if ((lab[i] < 0) == (pass == 0))
                image_draw_segment(&drawn, seg + 4 * i, colour[lab[i] < 0 ? 2 : lab[i]]);
    rc = warp_image(&front, "demo", &photo, &h, size, P2_INTERP_BICUBIC);
    if (rc == CLI_OK)
        rc = demo_write_named(dir, "auto_photo", &photo);
    if (rc == CLI_OK)
        rc = demo_write_named(dir, "auto_segments", &drawn);
    if (rc == CLI_OK)
        rc = demo_write_named(dir, "auto_frontal", &front);
done:
    free(photo.data);
    free(drawn.data);
    free(front.data);
    free(seg);
    free(lab);
    return rc;
}
