#pragma once
// Names of the device buffers of the chain: engine::Plan lists them with
// their sizes, the device chain allocates them under these labels, and the
// memory test matches the two.
#include <cstddef>

#include "chain_abi.h"

namespace semta::dsp {

namespace buffer_names {
inline constexpr const char* kScattererTable = "scatterer table";
inline constexpr const char* kChirpTable = "chirp table";
inline constexpr const char* kSignal = "echo signal";
inline constexpr const char* kBeamWeights = "beam weights";
inline constexpr const char* kElementCube = "element cube";
inline constexpr const char* kNoiseBasis = "noise basis";
inline constexpr const char* kChannelCube = "channel cube";
inline constexpr const char* kReferenceSpectrum = "reference spectrum";
inline constexpr const char* kDopplerWindow = "doppler window";
inline constexpr const char* kPowerCube = "power cube";
inline constexpr const char* kCrossCube = "cross cube";
inline constexpr const char* kCfarRowSums = "cfar row sums";
inline constexpr const char* kNoiseEstimate = "noise estimate";
inline constexpr const char* kCfarAlpha = "cfar alpha";
inline constexpr const char* kCfarOsRank = "cfar os rank";
inline constexpr const char* kMtiWindow = "mti doppler window";
inline constexpr const char* kChainStatus = "chain status";
inline constexpr const char* kNoiseHistogram = "noise histogram";
inline constexpr const char* kHitMask = "hit mask";
inline constexpr const char* kIncoherentPower = "incoherent power";
inline constexpr const char* kIncoherentCross = "incoherent cross";
inline constexpr const char* kCompactionCounts = "compaction counts";
inline constexpr const char* kDetectionList = "detection list";
inline constexpr const char* kDifferenceBeam = "difference beam";
inline constexpr const char* kSumSpectra = "sum spectra";
inline constexpr const char* kMatchedTaps = "matched filter taps";
inline constexpr const char* kSparseCells = "sparse cells";
inline constexpr const char* kSparsePartials = "sparse partial sums";
inline constexpr const char* kSparseCross = "sparse cross";
inline constexpr const char* kSlotTable = "slot table";
}  // namespace buffer_names

// Cells per work-item of the ordered detection compaction (kernels/compact.cl).
inline constexpr std::size_t kCompactionCellsPerGroup = SEMTA_COMPACTION_CHUNK;
inline constexpr std::size_t compaction_groups(std::size_t cells) {
  return (cells + kCompactionCellsPerGroup - 1) / kCompactionCellsPerGroup;
}

// Bins of the log-power histogram that estimates the noise floor for the
// fixed-threshold detector (kernels/threshold.cl).
inline constexpr std::size_t kNoiseHistogramBins = SEMTA_HIST_BINS;

}  // namespace semta::dsp
