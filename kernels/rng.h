/* rng.h: Philox4x32-10 draws at the semta key and counter,
 * shared by every kernel that needs random numbers. The generator itself is
 * Random123's (embedded at build time); key and counter conventions are in
 * host/core/philox.hpp:
 *   key = {seed, trial}, counter = {index, epoch, unit, stream}.
 * The conversion of draws to Gaussians is in noise.h (one copy, 16 lanes).
 */
#ifndef SEMTA_RNG_H
#define SEMTA_RNG_H
#include "Random123/philox.h"

#include "rng_streams.h"

inline philox4x32_ctr_t semta_philox(uint index, uint epoch, uint unit, uint stream, uint seed, uint trial) {
  philox4x32_ctr_t c = {{index, epoch, unit, stream}};
  philox4x32_key_t k = {{seed, trial}};
  return philox4x32(c, k);
}

#endif
