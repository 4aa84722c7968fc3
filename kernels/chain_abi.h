/* chain_abi.h: the constants and structs that the chain's kernels and their
 * host side both use, in one header compiled by both (the pattern of
 * ArrayFire's src/backend/opencl/kernel/KParam.hpp): the host includes it
 * from C++ (kernels/ is on the library's include path), the kernels get it
 * through the embedded sources. On the host the fields are cl_* types,
 * which have the OpenCL C sizes by definition, so the two layouts are the
 * same struct and no size assert has to keep them equal.
 */
#ifndef SEMTA_CHAIN_ABI_H
#define SEMTA_CHAIN_ABI_H

#ifdef __OPENCL_VERSION__
#define SEMTA_ABI_INT int
#define SEMTA_ABI_UINT uint
#define SEMTA_ABI_FLOAT float
#define SEMTA_ABI_DEFAULT(v)
#else
#include <CL/cl.h>
#define SEMTA_ABI_INT cl_int
#define SEMTA_ABI_UINT cl_uint
#define SEMTA_ABI_FLOAT cl_float
#define SEMTA_ABI_DEFAULT(v) = v
#endif

/* Lanes of the chain's vector kernels (float16 / double16 rows in
 * fastmath.h, complex16.h, philox_v16.h, cfar.cl): the host sizes every grid
 * that covers a row in units of this many samples, pads the echo rows to a
 * multiple of it (sim/radar_parameters.cpp samples_padded) and keeps the range
 * FFT length one (sim::smooth_fft_length). */
#define SEMTA_LANES 16

/* Blocks of SEMTA_LANES samples that one work-item of the echo synthesis
 * makes (echo_synthesis.cl BLOCKS; dsp/echo_synthesizer.hpp kBlocksPerItem). */
#define SEMTA_SYNTHESIS_BLOCKS 4

/* Bits of the chain's status word (one uint per chain, OR-ed by the kernels
 * with atomic_or, read and cleared by the host once per frame). */
#define SEMTA_STATUS_NONFINITE_POWER 1u /* range_doppler.cl power_cross: |sum|^2 not finite */
#define SEMTA_STATUS_NONFINITE_NOISE 2u /* cfar.cl row sums, threshold.cl histogram input */

/* Bins of the threshold detector's log-power histogram (threshold.cl); the
 * buffer holds them plus the floor written after them. */
#define SEMTA_HIST_BINS 4096

/* Cells per work-item of the ordered detection compaction (compact.cl). */
#define SEMTA_COMPACTION_CHUNK 4096

/* How a detection of CPI `cpi` of an N-CPI frame is written into the hit
 * mask (detection_mark.h has the equations). Passed by value as a kernel
 * argument. */
typedef struct mark_params {
  SEMTA_ABI_INT cpi SEMTA_ABI_DEFAULT(0);                /* c, 0-based within the frame */
  SEMTA_ABI_INT cpis SEMTA_ABI_DEFAULT(1);               /* N */
  SEMTA_ABI_INT compensate SEMTA_ABI_DEFAULT(1);         /* 0: mark the cell only */
  SEMTA_ABI_FLOAT bins_per_mps_cpi SEMTA_ABI_DEFAULT(0); /* T_cpi / dr: range bins moved per (m/s) per CPI */
  SEMTA_ABI_FLOAT velocity_bin SEMTA_ABI_DEFAULT(0);     /* dv, m/s per Doppler row */
} mark_params;

/* One slot of a batched launch (dsp/device_chain.hpp): the launch's grid
 * has one index per entry of a small table of these (the slots that take
 * part, in any order), and each work-item finds its slot's buffers at
 * slot * stride in the batch's buffers. */
#define SEMTA_SLOT_INCOHERENT 1u /* the slot's frame integrates incoherently */
#define SEMTA_SLOT_ACCUMULATE 2u /* add into the incoherent sums (not the frame's first CPI) */
typedef struct slot_entry {
  SEMTA_ABI_UINT slot SEMTA_ABI_DEFAULT(0);   /* the slot's index in the batch */
  SEMTA_ABI_UINT flags SEMTA_ABI_DEFAULT(0);  /* SEMTA_SLOT_* */
  SEMTA_ABI_UINT offset SEMTA_ABI_DEFAULT(0); /* a per-slot element offset the stage defines */
  SEMTA_ABI_UINT spare SEMTA_ABI_DEFAULT(0);  /* keeps the entry 16 bytes (uint4 alignment) */
} slot_entry;

/* One slot of a batched beamforming launch (beamform.cl): the slot and the
 * Philox counter words of its CPI's receiver noise (beamformer.hpp
 * NoiseCounter); 32 bytes. */
typedef struct beam_slot {
  SEMTA_ABI_UINT slot SEMTA_ABI_DEFAULT(0);
  SEMTA_ABI_UINT epoch SEMTA_ABI_DEFAULT(0);
  SEMTA_ABI_UINT unit SEMTA_ABI_DEFAULT(0);
  SEMTA_ABI_UINT seed SEMTA_ABI_DEFAULT(0);
  SEMTA_ABI_UINT trial SEMTA_ABI_DEFAULT(0);
  SEMTA_ABI_UINT spare0 SEMTA_ABI_DEFAULT(0);
  SEMTA_ABI_UINT spare1 SEMTA_ABI_DEFAULT(0);
  SEMTA_ABI_UINT spare2 SEMTA_ABI_DEFAULT(0);
} beam_slot;

#endif
