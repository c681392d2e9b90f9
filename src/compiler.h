/*
 * compiler.h — the attribute and clone macros (private; layer 1, the
 * kernel).  Each is empty, or plain `static inline`, where the compiler
 * lacks the attribute, so that the code stays C99.
 */
#ifndef P2_COMPILER_H
#define P2_COMPILER_H

#if defined(__GNUC__)
#  define P2_INLINE static inline __attribute__((always_inline))
#  define P2_COLD __attribute__((noinline, cold))  /* a slow path, out of line */
#  define P2_LIKELY(x) __builtin_expect(!!(x), 1)
#  define P2_ALIGNED32 __attribute__((aligned(32)))
#else
#  define P2_INLINE static inline
#  define P2_COLD
#  define P2_LIKELY(x) (x)
#  define P2_ALIGNED32
#endif

/*
 * The hot loops (conditioning, the DLT's rows, the streaming QR, the finite
 * check of long arrays) are compiled for x86-64-v3 (AVX2, FMA) and the
 * baseline on x86-64 Linux with GCC, the right one chosen at load time;
 * P2_CLONES_V4 adds x86-64-v4 (AVX-512: 32 vector registers).  C99 mode
 * contracts no a * b + c into an FMA, so every clone gives the same bits.
 * P2_NO_SLP turns off GCC's superword vectoriser for one function, where
 * its shuffles cost more than they save.
 */
#if defined(__GNUC__) && defined(__x86_64__) && defined(__gnu_linux__) && !defined(__clang__)
#  define P2_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#  define P2_CLONES_V4 \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#  define P2_NO_SLP __attribute__((optimize("no-tree-slp-vectorize")))
#else
#  define P2_CLONES
#  define P2_CLONES_V4
#  define P2_NO_SLP
#endif

#endif /* P2_COMPILER_H */
