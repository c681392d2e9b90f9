/* jpeg_writer OUT W H CHANNELS MODE: a test picture (a smooth gradient)
 * written by libjpeg as MODE "baseline", "progressive" or "arithmetic"
 * (CHANNELS 1 or 3), or "cmyk" (CHANNELS 4), for
 * the JPEG cases of tests/check_cli_files.sh that p2geom's own writer
 * (baseline only) cannot make. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jpeglib.h>

int main(int argc, char **argv)
{
    if (argc != 6)
        return fprintf(stderr, "usage: jpeg_writer OUT W H CHANNELS MODE\n"), 2;
    int w = atoi(argv[2]), h = atoi(argv[3]), c = atoi(argv[4]);
    const char *mode = argv[5];
    int cmyk = strcmp(mode, "cmyk") == 0;
    if (w < 1 || h < 1 || (cmyk ? c != 4 : c != 1 && c != 3))
        return fprintf(stderr, "jpeg_writer: bad size or channels\n"), 2;
    FILE *f = fopen(argv[1], "wb");
    unsigned char *row = malloc((size_t)w * (size_t)c);
    if (!f || !row)
        return perror(argv[1]), 1;
    struct jpeg_compress_struct cinfo;
    struct jpeg_error_mgr jerr;
    cinfo.err = jpeg_std_error(&jerr); /* errors exit: a test helper */
    jpeg_create_compress(&cinfo);
    jpeg_stdio_dest(&cinfo, f);
    cinfo.image_width = (JDIMENSION)w;
    cinfo.image_height = (JDIMENSION)h;
    cinfo.input_components = c;
    cinfo.in_color_space = cmyk ? JCS_CMYK : c == 1 ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, 95, TRUE);
    if (strcmp(mode, "progressive") == 0)
        jpeg_simple_progression(&cinfo);
    else if (strcmp(mode, "arithmetic") == 0)
        cinfo.arith_code = TRUE;
    else if (strcmp(mode, "baseline") != 0 && !cmyk)
        return fprintf(stderr, "jpeg_writer: unknown mode %s\n", mode), 2;
    jpeg_start_compress(&cinfo, TRUE);
    while (cinfo.next_scanline < cinfo.image_height) {
        int y = (int)cinfo.next_scanline;
        for (int x = 0; x < w; x++)
            for (int k = 0; k < c; k++)
                row[x * c + k] = (unsigned char)((255 * x / w + 128 * k + 255 * y / h / 2) % 256);
        JSAMPROW r = row;
        jpeg_write_scanlines(&cinfo, &r, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
    free(row);
    return fclose(f) == 0 ? 0 : 1;
}
