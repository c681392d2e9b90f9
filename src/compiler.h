/*
 * compiler.h — the attribute and clone macros of the library (private,
 * layer 1: the kernel).  Each one is empty, or a plain `static inline`,
 * where the compiler lacks the attribute, so that the code is C99.
 */
#ifndef P2_COMPILER_H
#define P2_COMPILER_H

/* inlined even where the compiler's heuristics would not (the hot kernels) */
#if defined(__GNUC__)
#  define P2_INLINE static inline __attribute__((always_inline))
#else
#  define P2_INLINE static inline
#endif

/* a slow path: out of line, and out of the way of the fast one */
#if defined(__GNUC__)
#  define P2_COLD __attribute__((noinline, cold))
#  define P2_LIKELY(x) __builtin_expect(!!(x), 1)
#else
#  define P2_COLD
#  define P2_LIKELY(x) (x)
#endif

/* an object aligned to 32 bytes (the AVX2 loads of the streaming QR) */
#if defined(__GNUC__)
#  define P2_ALIGNED32 __attribute__((aligned(32)))
#else
#  define P2_ALIGNED32
#endif

/*
 * The hot loops over the points (conditioning, the DLT's rows, the
 * streaming QR, the finite check of long arrays) are compiled twice on
 * x86-64 Linux with GCC, for the baseline and for x86-64-v3 (AVX2, FMA),
 * the right one chosen when the library is loaded; elsewhere once.
 * P2_CLONES_V4 adds x86-64-v4 (the AVX-512 encodings: 32 vector
 * registers) for the 4-point solve.  C99 mode contracts no a * b + c into
 * a fused multiply-add, so every clone computes the same operations and
 * gives the same bits.
 */
#if defined(__GNUC__) && defined(__x86_64__) && defined(__gnu_linux__) && !defined(__clang__)
#  define P2_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#  define P2_CLONES_V4 \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#  define P2_CLONES
#  define P2_CLONES_V4
#endif

/*
 * GCC's superword vectoriser pairs scalars of straight-line code into
 * vectors, sometimes at the cost of more shuffles (and spills) than it
 * saves: P2_NO_SLP turns it off for one function.
 */
#if defined(__GNUC__) && !defined(__clang__)
#  define P2_NO_SLP __attribute__((optimize("no-tree-slp-vectorize")))
#else
#  define P2_NO_SLP
#endif

#endif /* P2_COMPILER_H */
