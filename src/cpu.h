/*
 * cpu.h — the one dispatch (private; layer 1, the kernel).
 *
 * A level is an instruction set that kernels are written for:
 *
 *   P2_LEVEL_BASE    the compiler's code for the build's target, always
 *   P2_LEVEL_AVX2    x86-64 with AVX2 and FMA (src/NAME_avx2.c files, -mavx2 -mfma)
 *   P2_LEVEL_AVX512  x86-64 with AVX-512 F, VL, BW, DQ and BMI2
 *                    (src/NAME_avx512.c files), the AVX2 level's features included
 *
 * cpu.c detects the processor once (thread-safely, on first use) and
 * takes away the levels named in the environment variable P2GEOM_DISABLE
 * (a comma-separated list: "avx512", "avx2"; a level taken away takes the
 * levels above it along, so P2GEOM_DISABLE=avx2 leaves the base level).
 * A level is usable when it is built (src/meson.build compiles its
 * static library), the processor has it and it is not taken away.
 *
 * A module that has kernels for several levels keeps one table per level
 * (a struct of function pointers, or one function pointer) in a constant
 * array indexed by level, NULL where it has none:
 *
 *     static const p2__map_kernels *const levels[P2_LEVELS] = {
 *         &map_base, P2_AVX2(&p2__map_avx2), P2_AVX512(&p2__map_avx512)};
 *     const p2__map_kernels *k = P2_KERNELS(levels);
 *
 * P2_KERNELS is the table of the highest usable level that has one: an
 * index into the array by a number computed once, no test of the processor
 * per call.  src/README.md says how a kernel file for a level is added.
 */
#ifndef P2_CPU_H
#define P2_CPU_H

#include <stddef.h>

enum { P2_LEVEL_BASE, P2_LEVEL_AVX2, P2_LEVEL_AVX512, P2_LEVELS };

/* Whether level l is built, on this processor and not taken away (0/1). */
int p2__cpu_usable(int level);

/* The highest usable level whose bit is set in mask (bit l: level l has a
 * table); P2_LEVEL_BASE, whose bit is always taken as set, at least. */
int p2__cpu_best(unsigned mask);

/* The name of level l ("base", "avx2", "avx512"), or NULL. */
const char *p2__cpu_name(int level);

/* The one guard of the build's levels: src/meson.build defines
 * P2_BUILD_AVX2 / P2_BUILD_AVX512 for the library when it compiles that
 * level's static library; a table of a level that is not built is NULL
 * (so that nothing refers to a symbol that is not there). */
#ifdef P2_BUILD_AVX2
#  define P2_AVX2(table) (table)
#else
#  define P2_AVX2(table) NULL
#endif
#ifdef P2_BUILD_AVX512
#  define P2_AVX512(table) (table)
#else
#  define P2_AVX512(table) NULL
#endif

/* The entry of levels[P2_LEVELS] of the highest usable level that has one. */
#define P2_KERNELS(levels)                                                \
    ((levels)[p2__cpu_best((unsigned)((levels)[P2_LEVEL_AVX2] != NULL) << 1 | \
                           (unsigned)((levels)[P2_LEVEL_AVX512] != NULL) << 2)])

/* The entry of level l itself when that level is usable, else NULL: for
 * the tests, which run every level the machine has. */
#define P2_KERNELS_AT(levels, l) \
    ((l) >= 0 && (l) < P2_LEVELS && p2__cpu_usable(l) ? (levels)[l] : NULL)

#endif /* P2_CPU_H */
