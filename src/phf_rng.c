/* phf_rng.c -- PCG32 (XSH RR 64/32), following the reference pcg-c-basic. */
#include <math.h>
#include "phf/phf_rng.h"

#define PCG32_MULT 6364136223846793005ULL

/* One step.  The public functions below are exported, so in a
 * position-independent build the compiler may not inline a call to
 * phf_rng_next even here (another definition could interpose): they all
 * step through this private copy, which it inlines (the optimisers draw
 * ~190 k numbers a plan, two steps per phf_rng_uniform).  Same stream. */
static uint32_t pcg_next(phf_rng *rng)
{
    uint64_t old = rng->state;
    uint32_t xorshifted, rot;
    rng->state = old * PCG32_MULT + rng->inc;
    xorshifted = (uint32_t)(((old >> 18u) ^ old) >> 27u);
    rot = (uint32_t)(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
}

/* phf_rng_uniform's value, for phf_rng_range without an exported call. */
static double pcg_uniform(phf_rng *rng)
{
    /* 27 + 26 bits: the classic exact construction of a double in [0,1). */
    uint32_t a = pcg_next(rng) >> 5;
    uint32_t b = pcg_next(rng) >> 6;
    return ((double)a * 67108864.0 + (double)b) * (1.0 / 9007199254740992.0);
}

/* The public functions return values, not statuses: a NULL generator
 * draws nothing and gives 0 (next, below), NaN (uniform, range) or leaves
 * nothing seeded (phf_rng.h).  One test per call; pcg_next stays bare. */
uint32_t phf_rng_next(phf_rng *rng)
{
    if (!rng) return 0u;
    return pcg_next(rng);
}

void phf_rng_seed(phf_rng *rng, uint64_t seed, uint64_t stream)
{
    if (!rng) return;
    rng->state = 0u;
    rng->inc = (stream << 1u) | 1u;
    (void)pcg_next(rng);
    rng->state += seed;
    (void)pcg_next(rng);
}

double phf_rng_uniform(phf_rng *rng)
{
    if (!rng) return (double)NAN;
    return pcg_uniform(rng);
}

phf_real phf_rng_range(phf_rng *rng, phf_real lo, phf_real hi)
{
    phf_real r;
    if (!rng) return (phf_real)NAN;
    r = lo + (phf_real)pcg_uniform(rng) * (hi - lo);
    /* Rounding can land exactly on hi; keep the interval half-open. */
    return (r < hi || !(hi > lo)) ? r : lo;
}

uint32_t phf_rng_below(phf_rng *rng, uint32_t n)
{
    uint32_t threshold, r = 0u;
    int tries;
    if (!rng || n == 0u) return 0u;
    threshold = (uint32_t)(-n) % n;
    /* Each try is rejected with probability < 1/2; the loop is bounded so
     * that every loop in the core has a fixed worst case (after 64
     * rejections, p < 2^-64, the small modulo bias is accepted). */
    for (tries = 0; tries < 64; ++tries) {
        r = pcg_next(rng);
        if (r >= threshold) break;
    }
    return r % n;
}
