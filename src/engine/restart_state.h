#pragma once
// Everything a Simulation needs to continue bit for bit: per-particle state including the positions at the
// last neighbor build, every pair / wall / mover contact history, and the step counters. io/checkpoint
// stores it; Simulation::capture and Simulation::restore fill and consume it. No MPI, no HDF5 here.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/particle_fields.h"
#include "core/vec3.h"
#include "neighbor/neighbor_list.h"
#include "physics/contact_law.h"

namespace sid {

struct PairRecord {
  PairKey key;
  ContactHistory h;
  bool touched = false;  // touching at the last force pass (HistoryMode::kContact keeps only those)
};

// A pass over pair records without holding them: the source calls the visitor once per record, in the same
// order on every call (a checkpoint writer makes one pass per column).
using PairVisitor = std::function<void(const PairRecord&)>;
using PairSource = std::function<void(const PairVisitor&)>;

// Particles: the kCheckpoint fields of core/particle_fields.h (on capture: this rank's owned ones; on
// restore: all of them, any order); the fields that never leave a rank stay empty.
struct RestartState : ParticleFields {
  // Contacts: every pair history once, every mover-contact history once.
  std::vector<PairRecord> pairs;
  std::vector<PairRecord> movers;
  Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero();  // the domain box (runs starting from a bed use it)
  // Counters.
  std::uint64_t step = 0, rebuilds = 0, lost = 0, movers_removed = 0, stale_springs = 0;
  double time = 0;
};

}  // namespace sid
