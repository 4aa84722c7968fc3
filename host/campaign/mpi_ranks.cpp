#include "campaign/mpi_ranks.hpp"

#include <cstdlib>

#include "core/errors.hpp"

#ifdef SEMTA_HAVE_MPI
#include <mpi.h>
#endif

namespace semta::campaign {
namespace {

// Ranks mpirun (OpenMPI, or a PMIx launcher) says this process has.
int launcher_world_size() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(var)) return std::atoi(v);
  return 0;
}

#ifdef SEMTA_HAVE_MPI
void finalize_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}
#endif

}  // namespace

bool mpi_built() {
#ifdef SEMTA_HAVE_MPI
  return true;
#else
  return false;
#endif
}

MpiRanks::MpiRanks() {
  const int launched = launcher_world_size();
#ifdef SEMTA_HAVE_MPI
  if (launched > 0) {
    MPI_Init(nullptr, nullptr);
    std::atexit(finalize_mpi);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
#else
  if (launched > 1)
    throw InputError("started by mpirun with " + std::to_string(launched) +
                     " ranks, but this semta was built without MPI (scripts/setup.sh installs libopenmpi-dev; "
                     "or use --shard K/N)");
#endif
}

const MpiRanks& MpiRanks::instance() {
  static const MpiRanks ranks;
  return ranks;
}

void MpiRanks::barrier() const {
#ifdef SEMTA_HAVE_MPI
  if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

std::string MpiRanks::broadcast(const std::string& value) const {
#ifdef SEMTA_HAVE_MPI
  if (size_ > 1) {
    int n = static_cast<int>(value.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string out = value;
    out.resize(static_cast<std::size_t>(n));
    MPI_Bcast(out.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
    return out;
  }
#endif
  return value;
}

}  // namespace semta::campaign
