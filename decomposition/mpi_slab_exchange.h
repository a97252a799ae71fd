#pragma once
// DomainExchange over MPI for slabs along x: neighbor-only messages for migration and the halo, one
// allgather of the (few) kinematic movers per rebuild, allreduce for global decisions.
#include <mpi.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "decomposition/domain_exchange.h"
#include "decomposition/halo_plan.h"
#include "decomposition/load_balance.h"
#include "decomposition/mpi_communicator.h"
#include "decomposition/slab_decomposition.h"

namespace sid {

class MpiSlabExchange final : public DomainExchange {
 public:
  MpiSlabExchange(MPI_Comm comm, SlabDecomposition slabs, int n_walls);
  // The channel cut into one slab per rank along x, faces snapped to columns `column_width` wide (the sensor
  // grid's; 0: one interaction range, pair cutoff + skin), each slab at least `range` thick, rebalanced by
  // `policy`. Throws std::invalid_argument when the channel is too short.
  static std::unique_ptr<MpiSlabExchange> channel(MPI_Comm comm, const Domain& d, double range, int n_walls,
                                                  const RebalancePolicy& policy, double column_width = 0);

  Communicator& comm() override { return mpi_; }
  bool owns(const Vec3& x) const override { return slabs_.owner(x[0]) == rank_; }
  void migrate(ParticleStore& s, SavedHistories& saved, MoverHistories& movers) override;
  void build_halo(ParticleStore& s, double range) override;
  void forward(ParticleStore& s, double dt) override;
  void maybe_rebalance(const ParticleStore& s, std::uint64_t step) override;
  // Rebalancing: policy (every N rebuilds or above an imbalance) and what happened (one line each).
  void set_policy(const RebalancePolicy& p) { policy_ = p; }
  const std::vector<std::string>& balance_log() const override { return log_; }
  double imbalance() const override { return imbalance_; }
  // Halo ghosts received from the two neighbor slabs at the last rebuild (each refreshed every step with its
  // kGhostForward fields, kForwardBytesPerGhost bytes).
  std::size_t halo_ghosts() const override { return ghosts_from_left_ + ghosts_from_right_; }
  std::vector<double> slab_faces() const override;
  const SlabDecomposition& slabs() const { return slabs_; }

 private:
  MPI_Comm comm_;
  MpiCommunicator mpi_;
  int rank_ = 0, size_ = 1;
  SlabDecomposition slabs_;
  int n_walls_ = 0;
  int left_ = -1, right_ = -1;
  // One halo exchange per step: the plan's list to `to`, the ghosts [first, first + n) from `from`.
  void forward_to(ParticleStore& s, const std::vector<std::int32_t>& send, int to, int from,
                  std::size_t first, std::size_t n, int tag);

  HaloPlan plan_;  // of the last rebuild: owned particles imaged on the neighbors, owned movers
  std::size_t ghosts_from_left_ = 0, ghosts_from_right_ = 0, first_ghost_left_ = 0, first_ghost_right_ = 0;
  std::vector<std::int32_t> mover_ghosts_;
  std::vector<std::byte> sbuf_, rbuf_;
  RebalancePolicy policy_;
  int rebuilds_since_ = 0;
  double imbalance_ = 1.0, imbalance_after_last_ = 1.0;
  std::vector<std::string> log_;
};

}  // namespace sid
