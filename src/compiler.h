/*
 * compiler.h — the attribute, clone and vector macros (private; layer 1,
 * the kernel).
 *
 * The library is written for GCC and Clang (and the compilers that take
 * their dialect): it uses their attributes and their portable vector
 * extension, which every target lowers to its own vectors (SSE2 and AVX on
 * x86-64, NEON on arm64) or to scalars.  There is no second, untested
 * spelling of any of this for other compilers: they stop here.
 */
#ifndef P2_COMPILER_H
#define P2_COMPILER_H

#if !defined(__GNUC__)
#  error "p2geom needs GCC or Clang (their attributes and vector extension)"
#endif

#define P2_INLINE static inline __attribute__((always_inline))
#define P2_COLD __attribute__((noinline, cold)) /* a slow path, out of line */
#define P2_LIKELY(x) __builtin_expect(!!(x), 1)
#define P2_ALIGNED32 __attribute__((aligned(32)))

/*
 * The vectors of the portable extension, the one set of typedefs: 2 or 4
 * doubles, and the 64-bit integers of their comparisons (a true lane is
 * -1).  p2_v4d_blk is an aligned view of a block of doubles (qr.c).
 * P2_SHUFFLE4 picks lanes i0..i3 of the 8 lanes of (a, b), P2_SHUFFLE2
 * lanes i0, i1 of the 4 of (a, b).
 */
typedef double p2_v2d __attribute__((vector_size(16)));
typedef long long p2_v2l __attribute__((vector_size(16)));
typedef double p2_v4d __attribute__((vector_size(32)));
typedef long long p2_v4l __attribute__((vector_size(32)));
typedef double p2_v4d_blk __attribute__((vector_size(32), aligned(32), may_alias));
#if defined(__clang__)
#  define P2_SHUFFLE2(a, b, i0, i1) __builtin_shufflevector(a, b, i0, i1)
#  define P2_SHUFFLE4(a, b, i0, i1, i2, i3) __builtin_shufflevector(a, b, i0, i1, i2, i3)
#else
#  define P2_SHUFFLE2(a, b, i0, i1) __builtin_shuffle(a, b, (p2_v2l){i0, i1})
#  define P2_SHUFFLE4(a, b, i0, i1, i2, i3) __builtin_shuffle(a, b, (p2_v4l){i0, i1, i2, i3})
#endif

/*
 * The hot loops of the estimators (conditioning, the DLT's rows, the
 * streaming QR, the finite check of long arrays, the sign count) are
 * compiled by the compiler for x86-64-v3 (AVX2, FMA) and the baseline on
 * x86-64 Linux with GCC, the right one chosen at load time; P2_CLONES_V4
 * adds x86-64-v4 (AVX-512: 32 vector registers).  The library is built
 * with -ffp-contract=off: no a * b + c becomes an FMA, so every clone
 * gives the same bits.  Hand-written kernels for an instruction set use the
 * dispatch of cpu.h instead.  P2_NO_SLP turns off GCC's superword
 * vectoriser for one function, where its shuffles cost more than they
 * save.
 */
#if defined(__x86_64__) && defined(__gnu_linux__) && !defined(__clang__)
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
