/*
 * fuzz_engine.c — one call of one exported function from the fuzzer's
 * bytes, and the contract of p2geom(3) checked on it:
 *
 *   - the status is P2_OK or a code of the function's ERRORS section;
 *   - the inputs are not written;
 *   - on failure every output is left untouched (outputs start as canary
 *     bytes and are compared), but an output named count under
 *     P2_ERANGE: the number of items a capacity must hold;
 *   - NaN or an infinity in any input is never accepted (P2_OK);
 *   - finite inputs and P2_OK give finite outputs (NaN only where the
 *     page says an output is "set to NaN"), never an infinity;
 *   - a second call gives the same status and the same bytes (no state);
 *   - an output that is the same object as an input of its type and
 *     length (allowed unless the page says otherwise) gives the same
 *     status and result as separate buffers.
 *
 * A violation prints the function, the rule and the arguments, then
 * aborts, which libFuzzer records as a crash with its input.  The time
 * limit is libFuzzer's -timeout.
 */
#include "fuzz_engine.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_PARAMS 24
#define CANARY 0xA5

#define MAX_ALLOCS 16

struct fz_in {
    const uint8_t *p;
    size_t n;
    double hist[32];
    unsigned nh;
    int nonfinite;           /* non-finite doubles drawn */
    void *allocs[MAX_ALLOCS];/* fz_alloc's, freed after the call */
    int nallocs;
};

void *fz_alloc(fz_in *in, size_t bytes)
{
    if (in->nallocs == MAX_ALLOCS)
        return NULL;
    void *p = malloc(bytes ? bytes : 1);
    in->allocs[in->nallocs++] = p;
    return p;
}

unsigned fz_byte(fz_in *in)
{
    if (in->n == 0)
        return 0;
    in->n--;
    return *in->p++;
}

static uint64_t bytes_le(fz_in *in, int k)
{
    uint64_t v = 0;
    for (int i = 0; i < k; i++)
        v |= (uint64_t)fz_byte(in) << (8 * i);
    return v;
}

static double remember(fz_in *in, double x)
{
    in->hist[in->nh++ % 32] = x;
    in->nonfinite += !isfinite(x);
    return x;
}

/* A double drawn so that small integers, repeats, near-repeats, extreme
 * exponents, subnormals and every bit pattern are all frequent. */
double fz_double(fz_in *in)
{
    unsigned tag = fz_byte(in) & 15;
    int8_t a = (int8_t)fz_byte(in);
    switch (tag) {
    case 0: case 1: case 2: case 3: case 4: case 5:
        return remember(in, a / 4.0);
    case 6:
        return remember(in, 0.0);
    case 7:
        return remember(in, a < 0 ? -1.0 : 1.0);
    case 8: {
        uint64_t bits = (uint64_t)(uint8_t)a | bytes_le(in, 7) << 8;
        double x;
        memcpy(&x, &bits, sizeof x);
        return remember(in, x);
    }
    case 9: { /* a 2^(8 e) */
        int8_t e = (int8_t)fz_byte(in);
        return remember(in, ldexp(a / 16.0, 8 * e));
    }
    case 10:
        return remember(in, in->nh ? in->hist[(uint8_t)a % (in->nh < 32 ? in->nh : 32)] : 0.0);
    case 11: { /* a neighbour of an earlier value */
        double x = in->nh ? in->hist[(in->nh - 1) % 32] : 1.0;
        return remember(in, x * (1.0 + ldexp(a, -44)));
    }
    case 12: {
        const double special[4] = {NAN, INFINITY, -INFINITY, -0.0};
        return remember(in, special[(uint8_t)a % 4]);
    }
    case 13: /* subnormal */
        return remember(in, ldexp((double)(int16_t)(a | bytes_le(in, 1) << 8), -1074));
    default: { /* uniform in [-1, 1] times 10^k */
        double u = (double)(uint16_t)((uint8_t)a | bytes_le(in, 1) << 8) / 32768.0 - 1.0;
        return remember(in, u * pow(10.0, (int)(fz_byte(in) % 13) - 6));
    }
    }
}

int fz_int(fz_in *in)
{
    unsigned b = fz_byte(in);
    if (b < 224)
        return (int)(b % 10) - 2; /* -2 .. 7: every enum of the header */
    return (int)(uint32_t)bytes_le(in, 4);
}

static double fz_tol(fz_in *in)
{
    static const double tols[8] = {1e-9, 0.0, 1e-12, 1e-6, 1e-3, 0.5, 1e-15, 1e-9};
    unsigned b = fz_byte(in);
    return b < 240 ? tols[b % 8] : fz_double(in);
}

static size_t fz_count(fz_in *in)
{
    unsigned b = fz_byte(in);
    return b < 192 ? b % 9 : b % 48;
}

/* ---- the arguments of one call ------------------------------------ */

typedef struct call {
    const fz_func *f;
    fz_slot base[MAX_PARAMS]; /* scalars; pointers to the inputs */
    void *in_copy[MAX_PARAMS];/* the inputs as drawn, to check them */
    size_t bytes[MAX_PARAMS]; /* size of each pointer argument */
    int is_null[MAX_PARAMS];
    int finite;               /* every double of every input is finite */
} call;

static size_t elements(const call *c, const fz_param *p)
{
    size_t items = p->count2 >= 0 ? c->base[p->count2].z : 1;
    return p->count >= 0 ? c->base[p->count].z * (size_t)p->per * items : (size_t)p->per;
}

static void fill_value(void *v, const fz_type *t, fz_in *in, int output, size_t n)
{
    if (t->fill && !output) {
        t->fill(v, in, n);
        return;
    }
    for (int k = 0; k < t->nfields; k++) {
        const fz_field *fd = &t->fields[k];
        char *at = (char *)v + fd->offset;
        for (int j = 0; j < fd->count; j++) {
            switch (fd->kind) {
            case FZ_F_SIZE: {
                unsigned b = fz_byte(in);
                size_t size = b < 240 ? t->size : b % 4 == 0 ? 0 : (b % 4) * 8;
                memcpy(at, &size, sizeof size);
                break;
            }
            case FZ_F_D: {
                if (output)
                    break;
                double x = fz_double(in);
                memcpy(at + j * sizeof x, &x, sizeof x);
                break;
            }
            case FZ_F_I: case FZ_F_U:
                if (!output) {
                    int x = fz_int(in);
                    memcpy(at + j * sizeof x, &x, sizeof x);
                }
                break;
            case FZ_F_B:
                if (!output)
                    at[j] = (char)fz_byte(in);
                break;
            case FZ_F_Z:
                if (!output) {
                    size_t x = fz_byte(in);
                    memcpy(at + j * sizeof x, &x, sizeof x);
                }
                break;
            }
        }
    }
}

void fz_fill_values(void *v, const fz_type *t, fz_in *in)
{
    fz_type plain = *t;
    plain.fill = NULL;
    fill_value(v, &plain, in, 0, 0);
}

static void draw(call *c, const fz_func *f, fz_in *in)
{
    memset(c, 0, sizeof *c);
    c->f = f;
    c->finite = 1;
    for (int i = 0; i < f->nparams; i++) {
        const fz_param *p = &f->params[i];
        switch (p->kind) {
        case FZ_DOUBLE: c->base[i].d = fz_double(in); break;
        case FZ_TOL: c->base[i].d = fz_tol(in); c->finite &= isfinite(c->base[i].d) != 0; break;
        case FZ_INT: c->base[i].i = fz_int(in); break;
        case FZ_COUNT: c->base[i].z = fz_count(in); break;
        case FZ_NAME: {
            unsigned b = fz_byte(in);
            if (b % 4 == 0)
                break; /* NULL */
            const char *name = fz_funcs[(b >> 2) % fz_nfuncs].name;
            size_t len = b % 4 == 1 ? fz_byte(in) % 24 : strlen(name);
            char *s = malloc(len + 1);
            for (size_t k = 0; k < len; k++) /* other bytes, never a NUL */
                s[k] = b % 4 == 1 ? (char)(fz_byte(in) | 1) : name[k];
            s[len] = '\0';
            c->base[i].p = s;
            c->bytes[i] = len + 1;
            c->in_copy[i] = malloc(len + 1);
            memcpy(c->in_copy[i], s, len + 1);
            break;
        }
        case FZ_WORKSIZE: {
            unsigned b = fz_byte(in) % 4;
            c->base[i].z = b == 0 ? 0 : b == 1 ? 8 * fz_byte(in) : b == 2 ? (size_t)1 << 16
                                              : (size_t)bytes_le(in, 2);
            break;
        }
        default: break;
        }
    }
    for (int i = 0; i < f->nparams; i++) {
        const fz_param *p = &f->params[i];
        if (p->kind != FZ_IN && p->kind != FZ_OUT && p->kind != FZ_WORK)
            continue;
        unsigned b = fz_byte(in);
        size_t n = p->kind == FZ_WORK ? c->base[p->count].z : elements(c, p);
        size_t bytes = p->kind == FZ_WORK ? n : n * p->type->size;
        c->bytes[i] = bytes;
        c->is_null[i] = p->optional || p->kind == FZ_WORK ? (b & 1) || (p->kind == FZ_WORK && n == 0)
                                                          : b == 255 || (n == 0 && (b & 1));
        if (c->is_null[i] || p->kind != FZ_IN)
            continue;
        char *v = malloc(bytes ? bytes : 1);
        size_t points = 0;
        for (int k = 0; k < f->nparams; k++)
            if (f->params[k].kind == FZ_COUNT) {
                points = c->base[k].z;
                break;
            }
        for (size_t e = 0; e < n; e++)
            fill_value(v + e * p->type->size, p->type, in, 0, points);
        c->base[i].p = v;
        c->in_copy[i] = malloc(bytes ? bytes : 1);
        memcpy(c->in_copy[i], v, bytes);
    }
    c->finite &= in->nonfinite == 0;
}

/* outputs of canary bytes, with their version members set as drawn */
typedef struct outs {
    void *p[MAX_PARAMS];
    void *before[MAX_PARAMS];
} outs;

static void make_outputs(outs *o, const call *c, fz_in *sizes)
{
    memset(o, 0, sizeof *o);
    for (int i = 0; i < c->f->nparams; i++) {
        const fz_param *p = &c->f->params[i];
        if ((p->kind != FZ_OUT && p->kind != FZ_WORK) || c->is_null[i])
            continue;
        size_t bytes = c->bytes[i];
        char *v = malloc(bytes ? bytes : 1);
        memset(v, CANARY, bytes);
        if (p->kind == FZ_OUT)
            for (size_t e = 0; e < elements(c, p); e++)
                fill_value(v + e * p->type->size, p->type, sizes, 1, 0);
        o->p[i] = v;
        o->before[i] = malloc(bytes ? bytes : 1);
        memcpy(o->before[i], v, bytes);
    }
}

static void free_outputs(outs *o)
{
    for (int i = 0; i < MAX_PARAMS; i++) {
        free(o->p[i]);
        free(o->before[i]);
    }
}

static int invoke(const call *c, const outs *o, int alias_out, int alias_in, void *alias)
{
    fz_slot s[MAX_PARAMS];
    for (int i = 0; i < c->f->nparams; i++) {
        int k = c->f->params[i].kind;
        s[i] = c->base[i];
        if (k == FZ_OUT || k == FZ_WORK)
            s[i].p = o->p[i];
        if (i == alias_out || i == alias_in)
            s[i].p = alias;
    }
    return c->f->call(s);
}

/* ---- reporting ----------------------------------------------------- */

static void dump(const call *c)
{
    for (int i = 0; i < c->f->nparams; i++) {
        const fz_param *p = &c->f->params[i];
        fprintf(stderr, "  %s:", p->name);
        if (p->kind == FZ_DOUBLE || p->kind == FZ_TOL)
            fprintf(stderr, " %a (%.17g)", c->base[i].d, c->base[i].d);
        else if (p->kind == FZ_INT)
            fprintf(stderr, " %d", c->base[i].i);
        else if (p->kind == FZ_COUNT || p->kind == FZ_WORKSIZE)
            fprintf(stderr, " %zu", c->base[i].z);
        else if (c->is_null[i])
            fprintf(stderr, " NULL");
        else if (p->kind == FZ_IN && p->type->fields[0].kind == FZ_F_D && p->type->nfields == 1) {
            const double *d = c->base[i].p;
            for (size_t k = 0; k < c->bytes[i] / sizeof(double) && k < 48; k++)
                fprintf(stderr, " %.17g", d[k]);
        } else
            fprintf(stderr, " (%zu bytes)", c->bytes[i]);
        fputc('\n', stderr);
    }
}

static void fail(const call *c, const char *rule, int rc)
{
    fprintf(stderr, "p2fuzz: %s returned %d: %s\n", c->f->name, rc, rule);
    dump(c);
    abort();
}

/* every double of an output is finite */
static int outputs_finite(const call *c, const outs *o)
{
    for (int i = 0; i < c->f->nparams; i++) {
        const fz_param *p = &c->f->params[i];
        if (p->kind != FZ_OUT || !o->p[i])
            continue;
        for (size_t e = 0; e < elements(c, p); e++)
            for (int k = 0; k < p->type->nfields; k++) {
                const fz_field *fd = &p->type->fields[k];
                if (fd->kind != FZ_F_D)
                    continue;
                const char *at = (const char *)o->p[i] + e * p->type->size + fd->offset;
                for (int j = 0; j < fd->count; j++) {
                    double x;
                    memcpy(&x, at + j * sizeof x, sizeof x);
                    if (!isfinite(x) && !(c->f->nan_ok && isnan(x)))
                        return 0;
                }
            }
    }
    return 1;
}

/* the members of two arrays of one type are equal bytes (padding aside) */
static int same_values(const fz_type *t, size_t n, const void *a, const void *b)
{
    for (size_t e = 0; e < n; e++)
        for (int k = 0; k < t->nfields; k++) {
            const fz_field *fd = &t->fields[k];
            size_t unit = fd->kind == FZ_F_D ? sizeof(double) : fd->kind == FZ_F_B ? 1
                        : fd->kind == FZ_F_I || fd->kind == FZ_F_U ? sizeof(int) : sizeof(size_t);
            size_t at = e * t->size + fd->offset;
            if (memcmp((const char *)a + at, (const char *)b + at, unit * (size_t)fd->count) != 0)
                return 0;
        }
    return 1;
}

static int same_outputs(const call *c, const outs *a, const outs *b, int skip)
{
    for (int i = 0; i < c->f->nparams; i++) {
        const fz_param *p = &c->f->params[i];
        if (i != skip && p->kind == FZ_OUT && a->p[i]
            && !same_values(p->type, elements(c, p), a->p[i], b->p[i]))
            return 0;
    }
    return 1;
}

static void check_inputs(const call *c, int rc)
{
    for (int i = 0; i < c->f->nparams; i++)
        if (c->in_copy[i] && memcmp(c->in_copy[i], c->base[i].p, c->bytes[i]) != 0)
            fail(c, "an input was written", rc);
}

/* an output that may be the same object as an input: same type, same length */
static int aliasable(const call *c, int o, int i)
{
    const fz_param *po = &c->f->params[o], *pi = &c->f->params[i];
    return po->kind == FZ_OUT && pi->kind == FZ_IN && po->type == pi->type
        && po->type->fill == NULL && po->type->fields[0].kind != FZ_F_SIZE
        && !c->is_null[o] && !c->is_null[i] && c->bytes[o] == c->bytes[i] && c->bytes[o] > 0;
}

static void check_aliases(const call *c, const outs *ref, int rc, fz_in *sizes0)
{
    for (int o = 0; o < c->f->nparams; o++)
        for (int i = 0; i < c->f->nparams; i++) {
            if (!aliasable(c, o, i))
                continue;
            fz_in sizes = *sizes0;
            outs other;
            make_outputs(&other, c, &sizes);
            void *buf = malloc(c->bytes[i]);
            memcpy(buf, c->in_copy[i], c->bytes[i]);
            int rc2 = invoke(c, &other, o, i, buf);
            if (rc2 != rc)
                fail(c, "an output aliasing an input changes the status", rc2);
            if (rc == P2_OK && (memcmp(buf, ref->p[o], c->bytes[o]) != 0
                                || !same_outputs(c, ref, &other, o)))
                fail(c, "an output aliasing an input changes the result", rc2);
            if (rc != P2_OK && memcmp(buf, c->in_copy[i], c->bytes[i]) != 0)
                fail(c, "failed with an aliased output and wrote it", rc2);
            free(buf);
            free_outputs(&other);
        }
}

/* ---- one run ------------------------------------------------------- */

void fz_run(const fz_func *f, const uint8_t *data, size_t size);

void fz_run(const fz_func *f, const uint8_t *data, size_t size)
{
    fz_in in = {data, size, {0}, 0, 0, {NULL}, 0};
    call c;
    draw(&c, f, &in);
    fz_in sizes = in; /* the version members of the outputs, drawn once */
    outs first, second;
    fz_in s1 = sizes, s2 = sizes;
    make_outputs(&first, &c, &s1);
    int rc = invoke(&c, &first, -1, -1, NULL);
    if (f->ret != FZ_RET_STATUS) {
        if (rc != 0 && f->ret == FZ_RET_STRING)
            fail(&c, "returned NULL", rc);
    } else {
        if (rc > 0 || rc < -31 || (rc < 0 && !(f->codes & FZ_CODE(rc))))
            fail(&c, "a code its page does not document", rc);
        check_inputs(&c, rc);
        /* the one exception, p2geom(3)'s capacity rule: under P2_ERANGE
         * an output named count holds the number of items needed */
        for (int i = 0; i < f->nparams; i++)
            if (first.p[i] && f->params[i].kind == FZ_OUT && rc != P2_OK
                && !(rc == P2_ERANGE && strcmp(f->params[i].name, "count") == 0)
                && memcmp(first.p[i], first.before[i], c.bytes[i]) != 0)
                fail(&c, "failed but wrote an output", rc);
        if (rc == P2_OK && !c.finite)
            fail(&c, "accepted NaN or an infinity", rc);
        if (rc == P2_OK && !outputs_finite(&c, &first))
            fail(&c, "finite inputs, P2_OK and a non-finite output", rc);
        make_outputs(&second, &c, &s2);
        int again = invoke(&c, &second, -1, -1, NULL);
        if (again != rc || !same_outputs(&c, &first, &second, -1))
            fail(&c, "a second call gives another answer", again);
        free_outputs(&second);
        if (f->alias_ok)
            check_aliases(&c, &first, rc, &sizes);
    }
    free_outputs(&first);
    for (int k = 0; k < in.nallocs; k++)
        free(in.allocs[k]);
    for (int i = 0; i < f->nparams; i++) {
        if (f->params[i].kind == FZ_IN || f->params[i].kind == FZ_NAME) {
            free(c.base[i].p);
            free(c.in_copy[i]);
        }
    }
}
