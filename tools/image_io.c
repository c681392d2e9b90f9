/* image_io.c — the picture files of the image subcommands: the format by
 * the file's signature (reading) or name (writing), the limits every
 * reader checks, binary PGM/PPM, and the atomic writer. */
/* realpath is XSI */
#define _XOPEN_SOURCE 700
#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "image_formats.h"
#include "image_io.h"

static size_t sample_bytes(int type) { return type == P2_SAMPLE_U16 ? 2 : 1; }

p2_image image_alloc(size_t w, size_t h, int channels, int type)
{
    p2_image im = {w, h, w * (size_t)channels * sample_bytes(type), channels, type, NULL};
    if (w && h && w <= ((size_t)1 << 30) && h <= ((size_t)1 << 30)
        && h <= SIZE_MAX / im.stride)
        im.data = calloc(h, im.stride);
    return im;
}

int image_error(const char *path, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "p2geom: %s: ", path);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return CLI_USAGE;
}

int image_size_ok(size_t w, size_t h, size_t max_pixels)
{
    return w >= 1 && h >= 1 && w <= max_pixels / h ? 0 : -1;
}

int image_check_pixels(const struct image_source *src, size_t w, size_t h)
{
    if (w == 0 || h == 0)
        return image_error(src->path, "the header declares an empty picture (%zux%zu)", w, h);
    if (image_size_ok(w, h, src->max_pixels) != 0)
        return image_error(src->path,
                           "the header declares %zux%zu pixels, more than the limit of %zu "
                           "(--max-pixels raises it)", w, h, src->max_pixels);
    return 0;
}

int image_check_bytes(const struct image_source *src, size_t w, size_t h, double need,
                      double ratio, const char *what)
{
    if (src->size < 0 || need <= ratio * (double)src->size)
        return 0;
    if (ratio == 1)
        return image_error(src->path,
                           "truncated: the header declares %zux%zu pixels, %.0f bytes of %s, "
                           "but the file holds %lld bytes", w, h, need, what, src->size);
    return image_error(src->path,
                       "the header declares %zux%zu pixels, which %s cannot encode in the "
                       "%lld bytes of the file (truncated or corrupt)", w, h, what, src->size);
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    if (n < m)
        return 0;
    for (size_t i = 0; i < m; i++) {
        char c = s[n - m + i];
        if ((c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c) != tail[i])
            return 0;
    }
    return 1;
}

/* ---- PGM / PPM ----------------------------------------------------- */

/*
 * The one header grammar of P5 and P6 (netpbm's): the magic number, then
 * width, height and maxval as decimal numbers, separated by white space
 * (blank, tab, CR, LF, VT, FF) and comments ('#' to the end of the line);
 * after maxval exactly one white-space character, then the samples.  Any
 * other byte between the fields is an error.
 */
static int pnm_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* the next header field, at most max: 0, or -1 when there is none */
static int pnm_field(FILE *f, unsigned long *v, unsigned long max, int last)
{
    int c = fgetc(f);
    for (;;) {
        if (c == '#')
            while (c != '\n' && c != '\r' && c != EOF)
                c = fgetc(f);
        else if (pnm_space(c))
            c = fgetc(f);
        else
            break;
    }
    if (c < '0' || c > '9')
        return -1;
    unsigned long x = 0;
    while (c >= '0' && c <= '9') {
        unsigned long d = (unsigned long)(c - '0');
        if (x > (max - d) / 10)
            return -1;
        x = 10 * x + d;
        c = fgetc(f);
    }
    /* the field ends in white space; before the samples, in exactly one */
    if (!pnm_space(c)) {
        if (last || c != '#')
            return -1;
        ungetc(c, f);
    }
    *v = x;
    return 0;
}

/* The samples, big-endian when 16-bit, checked against maxval and scaled
 * from 0..maxval to the full range of the sample type. */
static int pnm_samples(p2_image *r, unsigned long maxval, const char *path)
{
    size_t n = r->height * r->stride;
    unsigned char *p = r->data;
    if (r->type == P2_SAMPLE_U8) {
        if (maxval == 255)
            return 0;
        for (size_t i = 0; i < n; i++) {
            if (p[i] > maxval)
                return image_error(path, "a sample (%u) exceeds the maxval %lu", p[i], maxval);
            p[i] = (unsigned char)((p[i] * 255u + maxval / 2) / maxval);
        }
        return 0;
    }
    for (size_t i = 0; i < n; i += 2) {
        uint32_t v = (uint32_t)p[i] << 8 | p[i + 1];
        if (v > maxval)
            return image_error(path, "a sample (%u) exceeds the maxval %lu", (unsigned)v,
                               maxval);
        uint16_t s = (uint16_t)(maxval == 65535 ? v : (v * 65535u + maxval / 2) / maxval);
        memcpy(p + i, &s, 2);
    }
    return 0;
}

int image_pnm_read(p2_image *im, const struct image_source *src)
{
    FILE *f = src->f;
    char magic[2] = {0, 0};
    unsigned long w, h, maxval;
    if (fread(magic, 1, 2, f) != 2 || magic[0] != 'P' || (magic[1] != '5' && magic[1] != '6')) {
        if (magic[0] == 'P' && (magic[1] == '2' || magic[1] == '3'))
            return image_error(src->path, "a plain (text) PGM/PPM file (P2, P3) is not read; "
                                          "use binary PGM/PPM (P5, P6)");
        return image_error(src->path, "not a PNG, JPEG, or binary PGM or PPM (P5, P6) file");
    }
    if (pnm_field(f, &w, 1ul << 30, 0) || pnm_field(f, &h, 1ul << 30, 0))
        return image_error(src->path, "bad PGM/PPM header: the width and height must be "
                                      "numbers up to 2^30 separated by white space");
    if (pnm_field(f, &maxval, 65535, 1) || maxval == 0)
        return image_error(src->path, "bad PGM/PPM header: maxval must be a number from 1 "
                                      "to 65535 followed by one white-space character");
    int rc = image_check_pixels(src, w, h);
    if (rc)
        return rc;
    int c = magic[1] == '5' ? 1 : 3, type = maxval > 255 ? P2_SAMPLE_U16 : P2_SAMPLE_U8;
    double need = (double)w * (double)h * c * (double)sample_bytes(type);
    long here = ftell(f);
    struct image_source rest = *src;
    if (rest.size >= 0 && here >= 0)
        rest.size -= here;
    if ((rc = image_check_bytes(&rest, w, h, need, 1, "samples")) != 0)
        return rc;
    p2_image r = image_alloc(w, h, c, type);
    if (!r.data)
        return fprintf(stderr, "p2geom: %s: out of memory\n", src->path), CLI_FAIL;
    size_t n = r.stride * r.height;
    if (fread(r.data, 1, n, f) != n) {
        free(r.data);
        return image_error(src->path, "truncated PGM/PPM data");
    }
    if ((rc = pnm_samples(&r, maxval, src->path)) != 0) {
        free(r.data);
        return rc;
    }
    *im = r;
    return 0;
}

int image_pnm_write(FILE *f, const p2_image *im, int *err, char why[200])
{
    unsigned maxval = im->type == P2_SAMPLE_U16 ? 65535 : 255;
    size_t row = im->width * (size_t)im->channels * sample_bytes(im->type);
    unsigned char *buf = malloc(row);
    why[0] = '\0';
    *err = 0;
    if (!buf) {
        *err = ENOMEM;
        return -1;
    }
    int ok = fprintf(f, "P%c\n%zu %zu\n%u\n", im->channels == 1 ? '5' : '6', im->width,
                     im->height, maxval) > 0;
    for (size_t y = 0; ok && y < im->height; y++) {
        const unsigned char *p = (const unsigned char *)im->data + y * im->stride;
        if (im->type == P2_SAMPLE_U16)
            for (size_t i = 0; i < row; i += 2) {
                uint16_t v;
                memcpy(&v, p + i, 2);
                buf[i] = (unsigned char)(v >> 8);
                buf[i + 1] = (unsigned char)(v & 0xff);
            }
        else
            memcpy(buf, p, row);
        ok = fwrite(buf, 1, row, f) == row;
    }
    if (!ok)
        *err = errno;
    free(buf);
    return ok ? 0 : -1;
}

/* ---- by signature, by name ------------------------------------------- */

/*
 * A pipe or a device (/dev/stdin): read whole into memory, at most the
 * bytes of the largest picture allowed and 64 MiB more, so that the
 * signature can be read twice and the readers know the size.  0 with *out
 * the stream of the bytes, or CLI_USAGE / CLI_FAIL after the message.
 */
static int slurp(FILE **out, FILE *f, const char *path, size_t max_pixels, char **mem,
                 long long *size)
{
    size_t limit = max_pixels > (SIZE_MAX - ((size_t)64 << 20)) / 8
                       ? SIZE_MAX
                       : 8 * max_pixels + ((size_t)64 << 20);
    size_t n = 0, cap = 0, got;
    char *buf = NULL;
    do {
        if (n == cap) {
            size_t bigger = cap ? 2 * cap : (size_t)1 << 16;
            char *p = bigger > cap ? realloc(buf, bigger) : NULL;
            if (!p) {
                free(buf);
                return fprintf(stderr, "p2geom: %s: out of memory\n", path), CLI_FAIL;
            }
            buf = p;
            cap = bigger;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (n > limit) {
            free(buf);
            return image_error(path, "more than %zu bytes: larger than any picture of "
                                     "--max-pixels", limit);
        }
    } while (got > 0);
    if (ferror(f) || n == 0) {
        free(buf);
        return ferror(f) ? image_error(path, "cannot read: %s", strerror(errno))
                         : image_error(path, "an empty file");
    }
    if (!(*out = fmemopen(buf, n, "rb"))) {
        free(buf);
        return fprintf(stderr, "p2geom: %s: out of memory\n", path), CLI_FAIL;
    }
    *mem = buf;
    *size = (long long)n;
    return 0;
}

int image_read(p2_image *im, const char *path)
{
    return image_read_max(im, path, IMAGE_MAX_PIXELS);
}

int image_read_max(p2_image *im, const char *path, size_t max_pixels)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return image_error(path, "cannot open: %s", strerror(errno));
    struct stat st;
    struct image_source src = {f, path, -1, max_pixels};
    char *mem = NULL;
    if (fstat(fileno(f), &st) != 0) {
        fclose(f);
        return image_error(path, "cannot read: %s", strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) {
        fclose(f);
        return image_error(path, "is a directory");
    }
    if (S_ISREG(st.st_mode)) {
        src.size = (long long)st.st_size;
    } else {
        FILE *m = NULL;
        int rc = slurp(&m, f, path, max_pixels, &mem, &src.size);
        fclose(f);
        if (rc)
            return rc;
        src.f = f = m;
    }
    unsigned char sig[8] = {0};
    size_t got = fread(sig, 1, 8, f);
    int rc;
    if (got == 0 && ferror(f)) {
        rc = image_error(path, "cannot read: %s", strerror(errno));
    } else if (got == 0) {
        rc = image_error(path, "an empty file");
    } else if (got == 8 && memcmp(sig, "\x89PNG\r\n\x1a\n", 8) == 0) {
#ifdef P2_HAVE_PNG
        rewind(f);
        rc = image_png_read(im, &src);
#else
        rc = image_error(path, "PNG support was not built in (libpng); use PGM/PPM");
#endif
    } else if (got >= 3 && sig[0] == 0xff && sig[1] == 0xd8 && sig[2] == 0xff) {
#ifdef P2_HAVE_JPEG
        rewind(f);
        rc = image_jpeg_read(im, &src);
#else
        rc = image_error(path, "JPEG support was not built in (libjpeg); use PNG or PGM/PPM");
#endif
    } else {
        rewind(f);
        rc = image_pnm_read(im, &src);
    }
    fclose(f);
    free(mem);
    return rc;
}

enum { FMT_PNM, FMT_PNG, FMT_JPEG };

/* the format of an output name, or -1 after the message */
static int name_format(const char *path)
{
    int fmt = ends_with(path, ".png")                               ? FMT_PNG
              : ends_with(path, ".jpg") || ends_with(path, ".jpeg") ? FMT_JPEG
              : ends_with(path, ".pgm") || ends_with(path, ".ppm") || ends_with(path, ".pnm")
                  ? FMT_PNM
                  : -1;
    if (fmt < 0)
        return image_error(path, "the name must end in .png, .jpg, .jpeg, .pgm, .ppm or .pnm"), -1;
#ifndef P2_HAVE_PNG
    if (fmt == FMT_PNG)
        return image_error(path, "PNG support was not built in (libpng); use PGM/PPM"), -1;
#endif
#ifndef P2_HAVE_JPEG
    if (fmt == FMT_JPEG)
        return image_error(path, "JPEG support was not built in (libjpeg); use PNG or PGM/PPM"), -1;
#endif
    return fmt;
}

int image_write_name_ok(const char *path)
{
    return name_format(path) < 0 ? CLI_USAGE : 0;
}

/* the format of an output name for im, or -1 after the message */
static int output_format(const char *path, const p2_image *im)
{
    int fmt = name_format(path);
    if (fmt < 0)
        return -1;
    if (im->type == P2_SAMPLE_F32)
        return image_error(path, "only 8- and 16-bit pictures are written"), -1;
    if (fmt == FMT_PNM && im->channels != 1 && im->channels != 3)
        return image_error(path, "PGM/PPM holds 1 or 3 channels; use PNG"), -1;
    if (fmt == FMT_JPEG && im->channels != 1 && im->channels != 3)
        return image_error(path, "JPEG holds 1 or 3 channels (no alpha); use PNG"), -1;
    if (fmt == FMT_JPEG && im->type != P2_SAMPLE_U8)
        return image_error(path, "JPEG holds 8-bit samples; use PNG or PGM/PPM for 16 bits"), -1;
    return fmt;
}

static int encode(FILE *f, const p2_image *im, int fmt, int quality, int *err, char why[200])
{
#ifdef P2_HAVE_PNG
    if (fmt == FMT_PNG)
        return image_png_write(f, im, err, why);
#endif
#ifdef P2_HAVE_JPEG
    if (fmt == FMT_JPEG)
        return image_jpeg_write(f, im, quality, err, why);
#endif
    (void)quality;
    (void)fmt;
    return image_pnm_write(f, im, err, why);
}

static int write_failed(const char *path, int err, const char *why)
{
    fprintf(stderr, "p2geom: %s: write failed: %s%s%s%s\n", path,
            err ? strerror(err) : why[0] ? why : "unknown error", err && why[0] ? " (" : "",
            err && why[0] ? why : "", err && why[0] ? ")" : "");
    return CLI_FAIL;
}

/* The temporary file being written: removed when a signal ends the
 * program (SIGINT, SIGTERM, SIGHUP), which then ends as the signal says. */
static char *volatile pending;
static const int cleanup_signals[] = {SIGINT, SIGTERM, SIGHUP};

static void on_signal(int sig)
{
    char *p = pending;
    if (p)
        unlink(p);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void guard(char *tmp, struct sigaction old[3])
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    pending = tmp;
    for (int i = 0; i < 3; i++)
        sigaction(cleanup_signals[i], &sa, &old[i]);
}

static void unguard(const struct sigaction old[3])
{
    for (int i = 0; i < 3; i++)
        sigaction(cleanup_signals[i], &old[i], NULL);
    pending = NULL;
}

/* the encoded picture on f, flushed (and synced when sync) and closed:
 * 0, or -1 with *err and why */
static int encode_close(FILE *f, const p2_image *im, int fmt, int quality, int sync, int *err,
                        char why[200])
{
    int rc = encode(f, im, fmt, quality, err, why);
    if (rc == 0 && (fflush(f) != 0 || (sync && fsync(fileno(f)) != 0))) {
        rc = -1;
        *err = errno;
    }
    if (fclose(f) != 0 && rc == 0) {
        rc = -1;
        *err = errno;
    }
    return rc;
}

/* a device or a pipe (/dev/stdout, /dev/full): written in place, no
 * rename over it */
static int write_in_place(const char *path, const p2_image *im, int fmt, int quality)
{
    int err = 0;
    char why[200] = "";
    FILE *f = fopen(path, "wb");
    if (!f)
        return image_error(path, "cannot open: %s", strerror(errno)), CLI_FAIL;
    return encode_close(f, im, fmt, quality, 0, &err, why) ? write_failed(path, err, why) : 0;
}

/*
 * A regular file, new or replaced: the picture goes to a temporary file in
 * the same directory (rename is atomic there) with the mode a new file
 * would have, or the replaced file's, then is renamed over dest.  On
 * failure the temporary file is removed and dest is untouched.
 */
static int write_atomic(const char *path, const char *dest, const struct stat *old_st,
                        const p2_image *im, int fmt, int quality)
{
    int err = 0;
    char why[200] = "";
    size_t n = strlen(dest);
    static const char suffix[] = ".p2geom-XXXXXX";
    char *tmp = malloc(n + sizeof suffix);
    if (!tmp)
        return write_failed(path, ENOMEM, "");
    memcpy(tmp, dest, n);
    memcpy(tmp + n, suffix, sizeof suffix);
    struct sigaction old[3];
    guard(tmp, old);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        fprintf(stderr, "p2geom: %s: cannot create a file in its directory: %s\n", path,
                strerror(errno));
        unguard(old);
        free(tmp);
        return CLI_FAIL;
    }
    mode_t mask = umask(0);
    umask(mask);
    (void)fchmod(fd, old_st ? (old_st->st_mode & 07777) : (0666 & ~mask));
    FILE *f = fdopen(fd, "wb");
    int rc = -1;
    if (!f) {
        err = errno;
        close(fd);
    } else {
        rc = encode_close(f, im, fmt, quality, 1, &err, why);
    }
    if (rc == 0 && rename(tmp, dest) != 0) {
        rc = -1;
        err = errno;
    }
    if (rc != 0)
        unlink(tmp);
    unguard(old);
    free(tmp);
    return rc ? write_failed(path, err, why) : 0;
}

int image_write(const char *path, const p2_image *im)
{
    return image_write_q(path, im, 0);
}

int image_write_q(const char *path, const p2_image *im, int quality)
{
    int fmt = output_format(path, im);
    if (fmt < 0)
        return CLI_USAGE;
    if (quality == 0)
        quality = IMAGE_JPEG_QUALITY;
    /* a write beyond the file-size limit fails with EFBIG instead of
     * killing the program, so that the temporary file is removed */
    signal(SIGXFSZ, SIG_IGN);
    struct stat st, lst;
    int exists = stat(path, &st) == 0;
    if (exists && !S_ISREG(st.st_mode))
        return write_in_place(path, im, fmt, quality);
    /* a symbolic link to a file: the file is replaced, the link kept */
    char *target = NULL;
    if (exists && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode))
        target = realpath(path, NULL);
    int rc = write_atomic(path, target ? target : path, exists ? &st : NULL, im, fmt, quality);
    free(target);
    return rc;
}
