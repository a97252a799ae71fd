#pragma once
// Everything a Simulation needs to continue bit for bit: per-particle state including the positions at the
// last neighbor build, every pair / wall / mover contact history, and the step counters. io/checkpoint
// stores it; Simulation::capture and Simulation::restore fill and consume it. No MPI, no HDF5 here.
#include <cstdint>
#include <vector>

#include "core/vec3.h"
#include "neighbor/neighbor_list.h"
#include "physics/contact_law.h"

namespace sid {

struct PairRecord {
  PairKey key;
  ContactHistory h;
  bool touched = false;  // touching at the last force pass (HistoryMode::kContact keeps only those)
};

struct RestartState {
  // Particles (on capture: this rank's owned ones; on restore: all of them, any order).
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> species;
  std::vector<std::uint8_t> flags;
  std::vector<double> radius, mass;
  std::vector<Vec3> x, v, w, f, t, x_build;
  int n_walls = 0;
  std::vector<ContactHistory> wall_history;  // [i * n_walls + k]
  std::vector<std::uint8_t> wall_touch;
  // Contacts: every pair history once, every mover-contact history once.
  std::vector<PairRecord> pairs;
  std::vector<PairRecord> movers;
  Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero();  // the domain box (runs starting from a bed use it)
  // Counters.
  std::uint64_t step = 0, rebuilds = 0, lost = 0, movers_removed = 0, stale_springs = 0;
  double time = 0;

  std::size_t size() const { return id.size(); }
};

}  // namespace sid
