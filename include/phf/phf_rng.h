/*
 * phf_rng.h -- the core's seeded pseudo-random number generator.
 *
 * PCG32 (O'Neill, "PCG: A Family of Simple Fast Space-Efficient
 * Statistically Good Algorithms for Random Number Generation", 2014;
 * pcg32_random_r of the reference "pcg-c-basic"): 64-bit state, 32-bit
 * output, a stream selector.  The state lives in a caller-owned struct, so
 * there is no hidden global generator anywhere in the library, and the same
 * seed gives the same sequence on every platform.
 */
#ifndef PHF_RNG_H
#define PHF_RNG_H

#include <stdint.h>
#include "phf_config.h"
#include "phf_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct phf_rng {
    uint64_t state;
    uint64_t inc;   /* always odd */
} phf_rng;

/* These return values, not statuses (the optimisers draw ~190 k numbers a
 * plan).  A NULL rng is safe: nothing is drawn or seeded, next and below
 * return 0, uniform and range NaN. */

/* Seeds the generator exactly as the reference pcg32_srandom_r(seed, stream). */
PHF_API void phf_rng_seed(phf_rng *rng, uint64_t seed, uint64_t stream);

/* Next 32 uniformly distributed bits. */
PHF_API uint32_t phf_rng_next(phf_rng *rng);

/* Uniform in [0, 1), 53 random bits (two outputs). */
PHF_API double phf_rng_uniform(phf_rng *rng);

/* Uniform in [lo, hi) (lo when lo == hi), as lo + u (hi - lo); with
 * hi < lo in (hi, lo]; NaN or infinite bounds are not checked (the result
 * is then NaN or infinite). */
PHF_API phf_real phf_rng_range(phf_rng *rng, phf_real lo, phf_real hi);

/* Uniform integer in [0, n), unbiased (rejection); 0 when n == 0. */
PHF_API uint32_t phf_rng_below(phf_rng *rng, uint32_t n);

#ifdef __cplusplus
}
#endif
#endif /* PHF_RNG_H */
