#pragma once
// The MPI ranks of `mpirun -n P semta campaign ...`: rank r runs shard r+1 of
// P into the same campaign directory, and rank 0 writes the tables once all
// are done. Built with MPI when CMake finds it (SEMTA_HAVE_MPI); MPI is
// initialised only when the process was started by mpirun (its environment
// says so), so a plain `semta campaign` never touches it. Without MPI in the
// build, a process started by mpirun with more than one rank is refused
// rather than letting every rank run the whole campaign.
#include <string>

namespace semta::campaign {

// Whether this build has MPI.
bool mpi_built();

class MpiRanks {
 public:
  static const MpiRanks& instance();
  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  // Rank 0's value on every rank.
  std::string broadcast(const std::string& value) const;

 private:
  MpiRanks();
  int rank_ = 0, size_ = 1;
};

}  // namespace semta::campaign
