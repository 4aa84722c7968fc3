/* rng_streams.h: the Philox stream ids (the fourth counter word), one list
 * for the host (host/core/philox.hpp, enum RngStream) and the kernels
 * (rng.h). Each independent use of random numbers has its own stream, so no
 * two uses ever share a draw. */
#ifndef SEMTA_RNG_STREAMS_H
#define SEMTA_RNG_STREAMS_H
#define SEMTA_STREAM_RECEIVER_NOISE 1u       /* complex Gaussian receiver noise, in-kernel */
#define SEMTA_STREAM_TIMING_JITTER 2u        /* per-unit, per-frame timing offsets (host) */
#define SEMTA_STREAM_SCATTERER_LAYOUT 3u     /* positions of the RCS ensemble scatterers (host) */
#define SEMTA_STREAM_ELEMENT_NOISE_BASIS 4u  /* noise components orthogonal to the beams; | (j << 8) for draw j */
#define SEMTA_STREAM_DETECTION_DRAWS 5u      /* no_simulation: detections, errors and false measurements (host) */
#endif
