/*
 * cpu.c — the levels this process runs (cpu.h): the processor detected
 * once, under pthread_once, minus the levels named in P2GEOM_DISABLE.
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "cpu.h"

static const char *const names[P2_LEVELS] = {"base", "avx2", "avx512"};

/* bit l: level l is usable; written once, by detect */
static unsigned usable_mask = 1u;
static pthread_once_t once = PTHREAD_ONCE_INIT;

/* the levels of this processor that this build compiled, bit l for level l */
static unsigned processor_levels(void)
{
    unsigned m = 1u;
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    /* __builtin_cpu_supports checks the operating system's support of the
     * vector registers too (XCR0), not only the CPUID bits */
    __builtin_cpu_init();
#  ifdef P2_BUILD_AVX2
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        m |= 1u << P2_LEVEL_AVX2;
#  endif
#  ifdef P2_BUILD_AVX512
    if ((m & (1u << P2_LEVEL_AVX2)) && __builtin_cpu_supports("avx512f")
        && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw")
        && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("bmi2"))
        m |= 1u << P2_LEVEL_AVX512;
#  endif
#endif
    return m;
}

/* the lowest level named in the comma-separated list s (spaces and case
 * ignored, unknown names too), P2_LEVELS when none is */
static int lowest_named(const char *s)
{
    int low = P2_LEVELS;
    while (s && *s) {
        char word[16];
        size_t k = 0;
        while (*s == ' ' || *s == ',')
            s++;
        while (*s && *s != ',') {
            if (*s != ' ' && k + 1 < sizeof word)
                word[k++] = (char)(*s >= 'A' && *s <= 'Z' ? *s - 'A' + 'a' : *s);
            s++;
        }
        word[k] = '\0';
        for (int l = P2_LEVEL_AVX2; l < P2_LEVELS; l++)
            if (strcmp(word, names[l]) == 0 && l < low)
                low = l;
    }
    return low;
}

static void detect(void)
{
    unsigned m = processor_levels();
    int low = lowest_named(getenv("P2GEOM_DISABLE"));
    /* a level is usable with every level below it: take away the first
     * one missing or named, and all above it */
    for (int l = P2_LEVEL_AVX2; l < P2_LEVELS; l++)
        if (l >= low || !(m & (1u << l)) || !(m & (1u << (l - 1))))
            m &= ~(1u << l);
    usable_mask = m;
}

static unsigned usable(void)
{
    (void)pthread_once(&once, detect);
    return usable_mask;
}

int p2__cpu_usable(int level)
{
    return level >= 0 && level < P2_LEVELS && (usable() >> level & 1u);
}

int p2__cpu_best(unsigned mask)
{
    unsigned m = usable() & (mask | 1u);
    int l = P2_LEVELS - 1;
    while (l > 0 && !(m >> l & 1u))
        l--;
    return l;
}

const char *p2__cpu_name(int level)
{
    return level >= 0 && level < P2_LEVELS ? names[level] : NULL;
}
