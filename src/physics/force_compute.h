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
};

// Contact history of kinematic movers against free particles, keyed by pair identity.
class MoverContacts {
 public:
  // Lists mover entries (owned and images) in (id, image) order; call after every rebuild.
  void index(const ParticleStore& s);
  void compute(ParticleStore& s, const NeighborList& nl, const Domain& d, const MaterialTable& mt, double dt,
               bool update, ForcePassStats& st);
  std::size_t active() const { return history_.size(); }
  const std::map<PairKey, ContactHistory>& histories() const { return history_; }
  std::map<PairKey, ContactHistory>& histories() { return history_; }

 private:
  std::vector<std::int32_t> movers_;
  std::map<PairKey, ContactHistory> history_;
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
