#pragma once
// What the time stepper needs from a domain decomposition, without MPI in sight: collective reductions,
// migration of particles (with their contact histories) to their owners, a halo of ghosts from the
// neighboring slabs, and the per-step refresh of those ghosts. decomposition/mpi_slab_exchange implements
// it with MPI; a single rank runs without one.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "core/particle_store.h"
#include "neighbor/neighbor_list.h"

namespace sid {

using SavedHistories = std::vector<std::pair<PairKey, ContactHistory>>;  // sorted by key
using MoverHistories = std::map<PairKey, TrackedHistory>;

class DomainExchange {
 public:
  virtual ~DomainExchange() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual double max_all(double v) = 0;
  virtual std::int64_t sum_all(std::int64_t v) = 0;
  // True on every rank when any rank's flag is set.
  bool any(bool flag) { return max_all(flag ? 1.0 : 0.0) > 0.0; }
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
};

}  // namespace sid
