#pragma once
// What the time stepper needs from a domain decomposition, without MPI in sight: collective reductions,
// migration of particles (with their contact histories) to their owners, a halo of ghosts from the
// neighboring slabs, and the per-step refresh of those ghosts. decomposition/mpi_slab_exchange implements
// it with MPI, SerialExchange (below) for one rank, so callers never test for "no exchange".
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/domain.h"
#include "core/particle_store.h"
#include "decomposition/communicator.h"
#include "neighbor/neighbor_list.h"
#include "physics/mover_history_table.h"

namespace sid {

using SavedHistories = std::vector<std::pair<PairKey, ContactHistory>>;  // sorted by key
using MoverHistories = MoverHistoryTable;

class DomainExchange {
 public:
  virtual ~DomainExchange() = default;
  // The ranks of this decomposition, for reductions and gathers.
  virtual Communicator& comm() = 0;
  int rank() { return comm().rank(); }
  int size() { return comm().size(); }
  double max_all(double v) { return comm().max_all(v); }
  std::int64_t sum_all(std::int64_t v) { return comm().sum_all(v); }
  double sum_all_double(double v) { return comm().sum_all_double(v); }
  bool any(bool flag) { return comm().any(flag); }
  // Whether this rank owns a particle at x (its slab).
  virtual bool owns(const Vec3& x) const = 0;
  // Sends owned particles that left this slab to their owners, with every saved pair history and mover
  // history that involves them; merges what arrives. Ghosts must be cleared.
  virtual void migrate(ParticleStore& s, SavedHistories& saved, MoverHistories& movers) = 0;
  // Appends ghosts: the neighbor slabs' owned particles within `range` of this slab, and every mover of every
  // rank that is not owned here.
  virtual void build_halo(ParticleStore& s, double range) = 0;
  // Called at every rebuild before migrate(): measures the per-column load and moves the slab faces when the
  // policy says so (the following migrate() then sends particles to their new owners).
  virtual void maybe_rebalance(const ParticleStore& s, std::uint64_t step) = 0;
  // Every step after the drift: halo ghosts take their owners' x, v, w; mover ghosts drift by dt v locally
  // (their owners do the same arithmetic, so the copies stay bit-identical).
  virtual void forward(ParticleStore& s, double dt) = 0;

  // Reporting (one rank: no halo, perfect balance, one slab spanning the box).
  virtual std::size_t halo_ghosts() const { return 0; }
  virtual double imbalance() const { return 1.0; }
  virtual const std::vector<std::string>& balance_log() const {
    static const std::vector<std::string> none;
    return none;
  }
  // Slab faces along x: rank r owns [faces[r], faces[r + 1]).
  virtual std::vector<double> slab_faces() const = 0;
};

// The whole domain on one rank: nothing to migrate, no halo, every reduction the identity.
class SerialExchange final : public DomainExchange {
 public:
  explicit SerialExchange(const Domain& d) : lo_(d.lo[0]), hi_(d.hi[0]) {}
  Communicator& comm() override { return comm_; }
  bool owns(const Vec3&) const override { return true; }
  void migrate(ParticleStore& s, SavedHistories&, MoverHistories&) override {
    if (s.n_ghost() != 0) throw std::logic_error("migrate with ghosts present");
  }
  void build_halo(ParticleStore&, double) override {}
  void maybe_rebalance(const ParticleStore&, std::uint64_t) override {}
  void forward(ParticleStore&, double) override {}
  std::vector<double> slab_faces() const override { return {lo_, hi_}; }

 private:
  SerialCommunicator comm_;
  double lo_, hi_;
};

}  // namespace sid
