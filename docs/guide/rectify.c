/* HZ example 2.12 in C: the frontal view of a rectangle from its four
 * imaged corners.  The library knows no file format, so this program reads
 * and writes binary PPM (P6, maxval 255); `p2geom` converts PNG to PPM.
 *
 *   cc -std=c99 rectify.c $(pkg-config --cflags --libs p2geom) -o rectify
 *   ./rectify photo.ppm frontal.ppm 118,52,566,118,548,402,92,446
 */
#include <p2geom.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a P6 file of maxval 255 into a malloc'ed buffer; 0 on success */
static int read_ppm(const char *path, unsigned char **pixels, size_t *w, size_t *h)
{
    FILE *f = fopen(path, "rb");
    unsigned long width, height, maxval;
    if (!f)
        return -1;
    int ok = fscanf(f, "P6 %lu %lu %lu", &width, &height, &maxval) == 3 && maxval == 255
             && fgetc(f) != EOF && width > 0 && height > 0 && width < 65536 && height < 65536;
    *pixels = ok ? malloc(width * height * 3) : NULL;
    ok = *pixels && fread(*pixels, 3, width * height, f) == width * height;
    fclose(f);
    if (!ok) {
        free(*pixels);
        return -1;
    }
    *w = width;
    *h = height;
    return 0;
}

static int write_ppm(const char *path, const unsigned char *pixels, size_t w, size_t h)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    int ok = fprintf(f, "P6\n%zu %zu\n255\n", w, h) > 0 && fwrite(pixels, 3, w * h, f) == w * h;
    return fclose(f) == 0 && ok ? 0 : -1;
}

int main(int argc, char **argv)
{
    double corners[8];
    if (argc != 4 || sscanf(argv[3], "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &corners[0], &corners[1],
                            &corners[2], &corners[3], &corners[4], &corners[5], &corners[6],
                            &corners[7]) != 8) {
        fprintf(stderr, "usage: rectify in.ppm out.ppm x1,y1,x2,y2,x3,y3,x4,y4\n");
        return 2;
    }
    unsigned char *photo;
    size_t w, h;
    if (read_ppm(argv[1], &photo, &w, &h) != 0) {
        fprintf(stderr, "rectify: %s: not a binary PPM of maxval 255\n", argv[1]);
        return 1;
    }

    /* H takes the corners (top-left, top-right, bottom-right, bottom-left)
     * to a rectangle; width and height 0: the mean side lengths */
    p2_mat3 H;
    size_t size[2];
    int rc = p2_rectify_corners(&H, size, corners, 0, 0, 1e-12);
    unsigned char *frontal = rc == P2_OK ? calloc(size[0] * size[1], 3) : NULL;
    if (rc == P2_OK && !frontal)
        rc = P2_ENOMEM;
    if (rc == P2_OK) {
        p2_image src = {w, h, w * 3, 3, P2_SAMPLE_U8, photo};
        p2_image dst = {size[0], size[1], size[0] * 3, 3, P2_SAMPLE_U8, frontal};
        p2_warp_options opt;
        memset(&opt, 0, sizeof opt);
        opt.size = sizeof opt;
        opt.interpolation = P2_INTERP_BICUBIC;
        rc = p2_warp(&dst, &src, &H, &opt);
    }
    if (rc != P2_OK) {
        fprintf(stderr, "rectify: %s\n", p2_strerror(rc));
        free(photo);
        free(frontal);
        return 1;
    }
    rc = write_ppm(argv[2], frontal, size[0], size[1]);
    printf("%zux%zu\n", size[0], size[1]);
    free(photo);
    free(frontal);
    return rc == 0 ? 0 : 1;
}
