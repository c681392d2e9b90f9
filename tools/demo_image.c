/* demo_image.c — p2geom demo --image DIR: a synthetic photograph of a
 * facade drawn by the program, and its rectification from the four imaged
 * corners of the facade (HZ example 2.12), written as DIR/photo.png and
 * DIR/rectified.png (.ppm when the tool is built without libpng).  Every
 * pixel is computed, nothing is random: the pictures are the same on every
 * run (tests/check_docs_images.py compares them with docs/). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "image_cli.h"
#include "image_io.h"

#define FW 480 /* the facade, frontal */
#define FH 360
#define PW 640 /* the photograph */
#define PH 480
#define SS 4   /* supersampling of the drawing, per axis */

/* where the photograph shows the facade's corners: top-left, top-right,
 * bottom-right, bottom-left, the outer edges of its corner pixels */
static const double photo_corners[8] = {118, 52, 566, 118, 548, 402, 92, 446};

static const unsigned char wall[3] = {222, 196, 160}, frame[3] = {250, 248, 240},
                           glass[3] = {70, 98, 130}, roof[3] = {150, 70, 55},
                           door[3] = {110, 72, 48};

/* the colour of the facade at (x, y) in [0, FW) x [0, FH) */
static const unsigned char *facade_at(double x, double y)
{
    if (y < 40)
        return roof;
    if (y < 48)
        return frame; /* the cornice */
    /* a door in the middle of the ground floor */
    if (y > 250 && fabs(x - 240) < 30)
        return y > 256 && fabs(x - 240) < 24 ? door : frame;
    /* 4 x 3 windows, 60 x 70, with 6-pixel frames and a cross bar */
    double cx = fmod(x - 30, 120), cy = fmod(y - 70, 100);
    int col = (int)((x - 30) / 120), row = (int)((y - 70) / 100);
    if (x >= 30 && y >= 70 && col < 4 && row < 3 && cx < 60 && cy < 70
        && !(row == 2 && (col == 1 || col == 2))) {
        if (cx < 6 || cx >= 54 || cy < 6 || cy >= 64 || fabs(cx - 30) < 2 || fabs(cy - 30) < 2)
            return frame;
        return glass;
    }
    return wall;
}

static void draw_facade(p2_image *im)
{
    unsigned char *p = im->data;
    for (int y = 0; y < FH; y++)
        for (int x = 0; x < FW; x++) {
            unsigned s[3] = {0, 0, 0};
            for (int j = 0; j < SS; j++)
                for (int i = 0; i < SS; i++) {
                    const unsigned char *c = facade_at(x - 0.5 + (i + 0.5) / SS,
                                                       y - 0.5 + (j + 0.5) / SS);
                    for (int k = 0; k < 3; k++)
                        s[k] += c[k];
                }
            for (int k = 0; k < 3; k++)
                p[(size_t)y * im->stride + 3 * (size_t)x + k] =
                    (unsigned char)((s[k] + SS * SS / 2) / (SS * SS));
        }
}

/* a sky over a pavement, the horizon at row 300 */
static void draw_background(p2_image *im)
{
    unsigned char *p = im->data;
    for (int y = 0; y < PH; y++)
        for (int x = 0; x < PW; x++) {
            unsigned char *q = p + (size_t)y * im->stride + 3 * (size_t)x;
            if (y < 300) {
                q[0] = (unsigned char)(150 + y / 6);
                q[1] = (unsigned char)(190 + y / 10);
                q[2] = 235;
            } else {
                unsigned v = (unsigned)(120 + ((x / 40 + y / 20) % 2) * 20);
                q[0] = q[1] = q[2] = (unsigned char)v;
            }
        }
}

int demo_write_named(const char *dir, const char *name, const p2_image *im)
{
    char path[4096];
#ifdef P2_HAVE_PNG
    const char *ext = "png";
#else
    const char *ext = "ppm";
#endif
    if ((size_t)snprintf(path, sizeof path, "%s/%s.%s", dir, name, ext) >= sizeof path) {
        fprintf(stderr, "p2geom demo: %s: name too long\n", dir);
        return CLI_USAGE;
    }
    int rc = image_write(path, im);
    if (rc == 0)
        printf("wrote %s (%zux%zu)\n", path, im->width, im->height);
    return rc;
}

int demo_image(const char *dir)
{
    p2_image facade = image_alloc(FW, FH, 3, P2_SAMPLE_U8);
    p2_image photo = image_alloc(PW, PH, 3, P2_SAMPLE_U8), rect = {0, 0, 0, 0, 0, NULL};
    int rc = CLI_FAIL;
    if (!facade.data || !photo.data) {
        fprintf(stderr, "p2geom demo: out of memory\n");
        goto done;
    }
    draw_facade(&facade);
    draw_background(&photo);
    /* the photograph: H_r sends the photo's corners to the facade's, so it
     * is the destination -> source map of the rendering */
    p2_mat3 hr;
    size_t size[2];
    int st = p2_rectify_corners(&hr, size, photo_corners, FW, FH, P2_TOL_DEFAULT);
    p2_warp_options o;
    memset(&o, 0, sizeof o);
    o.size = sizeof o;
    o.interpolation = P2_INTERP_BICUBIC;
    o.border = P2_BORDER_TRANSPARENT;
    o.flags = P2_WARP_INVERSE;
    if (st == P2_OK)
        st = p2_warp(&photo, &facade, &hr, &o);
    if (st != P2_OK) {
        rc = cli_fail("demo", st);
        goto done;
    }
    /* the rectification, as a user would do it: the four corners clicked
     * in the photograph, the size from the quadrilateral */
    st = p2_rectify_corners(&hr, size, photo_corners, 0, 0, P2_TOL_DEFAULT);
    if (st != P2_OK) {
        rc = cli_fail("demo", st);
        goto done;
    }
    printf("corners: %g,%g %g,%g %g,%g %g,%g -> %zux%zu\n", photo_corners[0], photo_corners[1],
           photo_corners[2], photo_corners[3], photo_corners[4], photo_corners[5],
           photo_corners[6], photo_corners[7], size[0], size[1]);
    rc = warp_image(&rect, "demo", &photo, &hr, size, P2_INTERP_BICUBIC);
    if (rc == CLI_OK)
        rc = demo_write_named(dir, "photo", &photo);
    if (rc == CLI_OK)
        rc = demo_write_named(dir, "rectified", &rect);
    if (rc == CLI_OK)
        rc = demo_auto(dir, &facade);
done:
    free(facade.data);
    free(photo.data);
    free(rect.data);
    return rc;
}
