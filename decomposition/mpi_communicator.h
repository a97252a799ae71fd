#pragma once
// Communicator over an MPI communicator (not owned).
#include <mpi.h>

#include "decomposition/communicator.h"

namespace sid {

class MpiCommunicator final : public Communicator {
 public:
  explicit MpiCommunicator(MPI_Comm comm);
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void sum(std::span<double> v) override;
  void sum(std::span<std::int64_t> v) override;
  void min(std::span<double> v) override;
  void max(std::span<double> v) override;
  std::vector<char> gather_bytes(std::span<const char> mine) override;
  MPI_Comm native() const { return comm_; }

 private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
};

}  // namespace sid
