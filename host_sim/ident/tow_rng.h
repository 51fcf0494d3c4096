/* tow_rng.h - the identification's and the synthetic records' random
 * stream: splitmix64 (Steele, Lea and Flood, "Fast splittable pseudorandom
 * number generators", OOPSLA 2014) and normal deviates by the Box-Muller
 * transform. Reproducible: the same seed gives the same stream on every
 * machine (no libc rand). */
#ifndef TOW_RNG_H
#define TOW_RNG_H

#include <math.h>
#include <stdint.h>

typedef struct {
    uint64_t s;
    double spare; /* Box-Muller's second deviate */
    int have_spare;
} tow_rng_t;

static inline void tow_rng_seed(tow_rng_t *r, uint64_t seed)
{
    r->s = seed, r->have_spare = 0, r->spare = 0.0;
}

static inline uint64_t tow_rng_next(tow_rng_t *r)
{
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* uniform in (0, 1): never 0, so log() is finite */
static inline double tow_rng_uniform(tow_rng_t *r)
{
    return ((double)(tow_rng_next(r) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/* uniform integer in [0, n), n > 0 (the small modulo bias of 2^64 % n is below 1e-9 for n < 2^32) */
static inline uint32_t tow_rng_below(tow_rng_t *r, uint32_t n)
{
    return (uint32_t)(tow_rng_next(r) % n);
}

static inline double tow_rng_normal(tow_rng_t *r)
{
    if (r->have_spare) {
        r->have_spare = 0;
        return r->spare;
    }
    const double u = tow_rng_uniform(r), v = tow_rng_uniform(r), g = sqrt(-2.0 * log(u));
    r->spare = g * sin(2.0 * M_PI * v), r->have_spare = 1;
    return g * cos(2.0 * M_PI * v);
}

#endif
