#pragma once
// Force passes over a ParticleStore: pairs (Verlet list), movers, walls, gravity, freeze.
// Pure computation on local data; knows nothing about ranks.
#include <functional>
#include <map>
#include <vector>

#include "core/domain.h"
#include "core/material_table.h"
#include "core/particle_store.h"
#include "neighbor/neighbor_list.h"
#include "physics/walls.h"

namespace sid {

struct ForcePassStats {
  std::size_t contacts = 0;  // touching pairs and wall contacts seen (ghost-side duplicates included)
  // Pair and mover contacts that re-formed while springs of an earlier touch were still stored: resumed in
  // HistoryMode::kLiggghts, reset in kContact (same duplicates as `contacts`).
  std::size_t stale_springs = 0;
};

// Contact history of kinematic movers against free particles, keyed by pair identity. The history mode
// ([interaction] history) applies as for pairs: kContact resets a contact that did not touch at the previous
// pass; kLiggghts keeps it until the next rebuild, which carries only contacts touching at the build.
class MoverContacts {
 public:
  // Lists mover entries (owned and images) in (id, image) order; call after every rebuild.
  void index(const ParticleStore& s);
  // Call after index() when the build replays a checkpointed one (the original run pruned already).
  void skip_next_prune() { prune_at_next_pass_ = false; }
  // Call right after compute_pair_forces of the same force pass (it numbers the pass).
  void compute(ParticleStore& s, const NeighborList& nl, const Domain& d, const MaterialTable& mt, double dt,
               bool update, ForcePassStats& st);
  std::size_t active() const { return history_.size(); }
  const std::map<PairKey, TrackedHistory>& histories() const { return history_; }
  std::map<PairKey, TrackedHistory>& histories() { return history_; }

 private:
  std::vector<std::int32_t> movers_;
  std::map<PairKey, TrackedHistory> history_;
  bool prune_at_next_pass_ = false;
};

void zero_forces(ParticleStore& s);
// Calls f(i, j, force on i) for every touching listed pair, i the lower id, without updating any history
// (measurements: contact stress, fabric).
void for_each_pair_contact(const ParticleStore& s, const NeighborList& nl, const Domain& d,
                           const MaterialTable& mt, double dt,
                           const std::function<void(std::size_t, std::size_t, const Vec3&)>& f);
void compute_pair_forces(ParticleStore& s, NeighborList& nl, const Domain& d, const MaterialTable& mt,
                         double dt, bool update, ForcePassStats& st);
// Particles that may touch each wall before the next rebuild (centre within R + skin of the plane).
using WallCandidates = std::vector<std::vector<std::int32_t>>;
WallCandidates wall_candidates(const ParticleStore& s, const std::vector<PlaneWall>& walls, double skin);
void compute_wall_forces(ParticleStore& s, const std::vector<PlaneWall>& walls, const WallCandidates& cand,
                         const MaterialTable& mt, double dt, bool update, ForcePassStats& st);
void add_gravity(ParticleStore& s, const Vec3& g);
void add_viscous(ParticleStore& s, double gamma);
void apply_freeze(ParticleStore& s);

}  // namespace sid
