#pragma once
// Force passes over a ParticleStore: pairs (Verlet list), movers, walls, gravity, freeze.
// Pure computation on local data; knows nothing about ranks.
#include <vector>

#include "core/domain.h"
#include "core/material_table.h"
#include "core/particle_store.h"
#include "neighbor/neighbor_list.h"
#include "physics/mover_history_table.h"
#include "physics/walls.h"

namespace sid {

// One contact of a force pass as observers see it (sensors, stress): i and j are store indices, i the lower
// global id; j < 0 marks wall -(j + 1); a mover contact has i or j a mover. force_i acts on i (j gets
// -force_i).
struct ContactRecord {
  std::int32_t i, j;
  Vec3 force_i;
  Vec3 branch;          // x_i - x_j at the image that touches (pairs), or the wall normal times the distance
  double normal_force;  // F_n of the normal model (spring + damping, no cohesion)
  double overlap;
};
// Where a force pass reports its contacts. The pass is a template on the sink, so the default (NoContacts)
// compiles to the plain loop and an observing pass pays one inlined push per contact, no virtual call.
struct NoContacts {
  static constexpr bool kRecords = false;
  SID_HOT_INLINE void add(const ContactRecord&) {}
};
struct ContactBuffer {
  static constexpr bool kRecords = true;
  std::vector<ContactRecord> records;
  SID_HOT_INLINE void add(const ContactRecord& r) { records.push_back(r); }
};

struct ForcePassStats {
  // Touching pairs, mover and wall contacts, each counted once over all ranks and periodic copies (pairs by
  // the copy whose lower-id grain is owned, mover and wall contacts by their owned free grain).
  std::size_t contacts = 0;
  // Pair and mover contacts that re-formed while springs of an earlier touch were still stored: resumed in
  // HistoryMode::kLiggghts, reset in kContact (counted like `contacts`).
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
  template <class Sink = NoContacts>
  void compute(ParticleStore& s, const NeighborList& nl, const Domain& d, const MaterialTable& mt, double dt,
               bool update, ForcePassStats& st, Sink& sink);
  void compute(ParticleStore& s, const NeighborList& nl, const Domain& d, const MaterialTable& mt, double dt,
               bool update, ForcePassStats& st) {
    NoContacts none;
    compute(s, nl, d, mt, dt, update, st, none);
  }
  std::size_t active() const { return history_.size(); }
  const std::vector<std::int32_t>& movers() const { return movers_; }
  const MoverHistoryTable& histories() const { return history_; }
  MoverHistoryTable& histories() { return history_; }

 private:
  std::vector<std::int32_t> movers_;
  MoverHistoryTable history_;
  bool prune_at_next_pass_ = false;
};

// The deepest pair overlap of the current positions relative to the smaller radius, over the pairs a force
// pass would see (Verlet pairs and mover pairs; walls left out), found from positions alone: nothing is
// written or copied, so a start check costs no memory. id_lo / id_hi name the first worst pair in pass order.
struct WorstOverlap {
  double ratio = 0;
  std::int64_t id_lo = 0, id_hi = 0;
};
WorstOverlap worst_pair_overlap(const ParticleStore& s, const NeighborList& nl, const MoverContacts& movers,
                                const Domain& d);

void zero_forces(ParticleStore& s);
template <class Sink = NoContacts>
void compute_pair_forces(ParticleStore& s, NeighborList& nl, const Domain& d, const MaterialTable& mt,
                         double dt, bool update, ForcePassStats& st, Sink& sink);
inline void compute_pair_forces(ParticleStore& s, NeighborList& nl, const Domain& d, const MaterialTable& mt,
                                double dt, bool update, ForcePassStats& st) {
  NoContacts none;
  compute_pair_forces(s, nl, d, mt, dt, update, st, none);
}
// Particles that may touch each wall before the next rebuild (centre within R + skin of the plane).
using WallCandidates = std::vector<std::vector<std::int32_t>>;
WallCandidates wall_candidates(const ParticleStore& s, const std::vector<PlaneWall>& walls, double skin);
template <class Sink = NoContacts>
void compute_wall_forces(ParticleStore& s, const std::vector<PlaneWall>& walls, const WallCandidates& cand,
                         const MaterialTable& mt, double dt, bool update, ForcePassStats& st, Sink& sink);
inline void compute_wall_forces(ParticleStore& s, const std::vector<PlaneWall>& walls,
                                const WallCandidates& cand, const MaterialTable& mt, double dt, bool update,
                                ForcePassStats& st) {
  NoContacts none;
  compute_wall_forces(s, walls, cand, mt, dt, update, st, none);
}
void add_gravity(ParticleStore& s, const Vec3& g);
void add_viscous(ParticleStore& s, double gamma);
void apply_freeze(ParticleStore& s);

}  // namespace sid
