/*
 * fuzz_engine.h — the types of the generated dispatch table (fuzz_table.c,
 * written by gen_harness.py) and of the engine that drives it
 * (fuzz_engine.c).  A function is described by its parameters, each with a
 * role (input, output, count, tolerance...) and a value type made of
 * doubles, ints and bytes; the engine builds every argument from the
 * fuzzer's bytes and checks the contract of p2geom(3) on each call.
 */
#ifndef P2_FUZZ_ENGINE_H
#define P2_FUZZ_ENGINE_H

#include <stddef.h>
#include <stdint.h>

#include "p2geom.h"

/* the bit of a status code in a function's set of documented codes */
#define FZ_CODE(c) (1u << (unsigned)(-(c)))

typedef struct fz_in fz_in;

enum fz_field_kind {
    FZ_F_D,    /* doubles */
    FZ_F_I,    /* ints */
    FZ_F_U,    /* unsigned ints */
    FZ_F_B,    /* bytes */
    FZ_F_Z,    /* size_t */
    FZ_F_SIZE  /* the version member `size_t size` of a struct */
};

typedef struct fz_field {
    size_t offset;
    int kind;  /* enum fz_field_kind */
    int count;
} fz_field;

typedef struct fz_type {
    const char *name;
    size_t size;
    const fz_field *fields;
    int nfields;
    /* a struct with pointers: its own rule (n: the call's count of points) */
    void (*fill)(void *v, fz_in *in, size_t n);
} fz_type;

enum fz_param_kind {
    FZ_DOUBLE,    /* a double scalar */
    FZ_TOL,       /* a tolerance */
    FZ_INT,       /* an int scalar: enum, flag, sign */
    FZ_COUNT,     /* size_t n: the count of counted arrays */
    FZ_WORKSIZE,  /* size_t work_size */
    FZ_WORK,      /* void *work, of work_size bytes (count: its index) */
    FZ_IN,        /* const T *: an input */
    FZ_OUT,       /* T *: an output */
    FZ_NAME       /* const char *: a function's name: NULL, a name of the
                   * table, or other bytes */
};

typedef struct fz_param {
    const char *name;
    int kind;            /* enum fz_param_kind */
    const fz_type *type; /* FZ_IN, FZ_OUT */
    int per;             /* elements per count (fixed arrays: the length) */
    int count;           /* index of the FZ_COUNT parameter, -1: fixed */
    int optional;        /* documented as possibly NULL */
    int count2;          /* index of a second count multiplying it (k items), -1 */
} fz_param;

typedef union fz_slot {
    void *p;
    double d;
    int i;
    size_t z;
} fz_slot;

enum fz_ret { FZ_RET_STATUS, FZ_RET_STRING, FZ_RET_STRING_OR_NULL };

typedef struct fz_func {
    const char *name;
    const fz_param *params;
    int nparams;
    unsigned codes;   /* FZ_CODE of every code in the ERRORS section */
    int ret;          /* enum fz_ret */
    int alias_ok;     /* outputs may be inputs (p2geom(3)), unless the page says */
    int nan_ok;       /* the page says some outputs are "set to NaN" */
    int (*call)(const fz_slot *s);
} fz_func;

extern const fz_func fz_funcs[];
extern const size_t fz_nfuncs;

/* the engine's stream decoders, for the fill rules of STRUCT_RULES: every
 * double drawn is an input (a non-finite one must be refused); fz_alloc's
 * memory lives until the call's checks are done */
double fz_double(fz_in *in);
int fz_int(fz_in *in);
unsigned fz_byte(fz_in *in);
void *fz_alloc(fz_in *in, size_t bytes);
void fz_fill_values(void *v, const fz_type *t, fz_in *in);

#endif /* P2_FUZZ_ENGINE_H */
