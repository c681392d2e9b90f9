/*
 * robust_sample.c — the random generator that lives in the call, and the
 * minimal samples it draws: uniform (RANSAC), or progressive (PROSAC, Chum
 * and Matas 2005) when the matches carry a quality.  Everything is in the
 * caller's state: the same seed gives the same samples on every machine
 * and in every thread.
 */
#include <math.h>

#include "robust.h"

/* splitmix64: spreads a 64-bit seed over the generator's state */
static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

void p2__rng_seed(p2__rng *r, uint64_t seed)
{
    for (int i = 0; i < 4; i++)
        r->s[i] = splitmix64(&seed);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

/* xoshiro256** (Blackman and Vigna) */
static uint64_t next64(p2__rng *r)
{
    uint64_t *s = r->s;
    uint64_t out = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return out;
}

/*
 * x mod k over the draws x >= 2^64 mod k: the remaining 2^64 - (2^64 mod k)
 * values are a whole number of periods of k, so every residue is equally
 * likely.  The sampler draws thousands of times below one k: its floor
 * 2^64 mod k (a 64-bit division) is computed once per k (below_of).
 */
typedef p2__below below;

static below below_of(size_t k)
{
    below b = {(uint64_t)k, (0 - (uint64_t)k) % (uint64_t)k};
    return b;
}

static inline size_t draw_below(p2__rng *r, const below *b)
{
    uint64_t x;
    do
        x = next64(r);
    while (x < b->floor);
    return (size_t)(x % b->k);
}

size_t p2__rng_below(p2__rng *r, size_t k)
{
    below b = below_of(k);
    return draw_below(r, &b);
}

/*
 * PROSAC's schedule: with T_N = max_iter samples in all, the expected
 * number of samples drawn from the best n matches alone is
 *     T_n = T_N prod_{i<m} (n - i) / (N - i),   T_{n+1} = T_n (n + 1) / (n + 1 - m),
 * and the pool grows from n to n + 1 at sample T'_{n+1} = T'_n + ceil(T_{n+1} - T_n),
 * T'_m = 1.  While it grows, each sample is the pool's newest match and
 * m - 1 others from the pool; once it holds all N, sampling is uniform.
 */
void p2__sampler_init(p2__sampler *s, uint64_t seed, size_t n, int m, const size_t *order,
                      int max_iter)
{
    p2__rng_seed(&s->rng, seed);
    s->n = n;
    s->m = m;
    s->order = order;
    s->pool = (size_t)m;
    s->t_prime = 1.0;
    double t = max_iter > 0 ? (double)max_iter : 1.0;
    for (int i = 0; i < m; i++)
        t *= (double)(m - i) / (double)(n - (size_t)i);
    s->t_n = t;
    s->all = below_of(n);
    s->older.k = 0; /* none yet */
}

static void grow(p2__sampler *s, int t)
{
    while (s->pool < s->n) {
        double next = s->t_n * (double)(s->pool + 1) / (double)(s->pool + 1 - (size_t)s->m);
        double at = s->t_prime + ceil(next - s->t_n);
        if (at > (double)t)
            break;
        s->t_n = next;
        s->t_prime = at;
        s->pool++;
    }
}

/* k distinct indices of [0, b->k) appended to idx[0 .. have) */
static void draw_distinct(p2__rng *r, size_t *idx, int have, int k, const below *b)
{
    for (int i = have; i < have + k; i++) {
        size_t x;
        int again;
        do {
            x = draw_below(r, b);
            again = 0;
            for (int j = 0; j < i; j++)
                again |= idx[j] == x;
        } while (again);
        idx[i] = x;
    }
}

void p2__sampler_draw(p2__sampler *s, size_t *idx, int t)
{
    if (!s->order) {
        draw_distinct(&s->rng, idx, 0, s->m, &s->all);
        return;
    }
    grow(s, t);
    if (s->pool < s->n) {
        idx[0] = s->pool - 1; /* the newest of the pool */
        if (s->older.k != s->pool - 1)
            s->older = below_of(s->pool - 1);
        draw_distinct(&s->rng, idx, 1, s->m - 1, &s->older);
    } else {
        draw_distinct(&s->rng, idx, 0, s->m, &s->all);
    }
    for (int i = 0; i < s->m; i++)
        idx[i] = s->order[idx[i]];
}
