#pragma once
// The impact experiment of an [impact] table as LIGGGHTS 3.8 commands (the authors' in.shock sequence with
// sid's [impact] settings), appended by `sid export-liggghts` to the exported set-up as in.impact, with the
// decks' dump pair every sensor sample so `sid measure` can read LIGGGHTS' run of the same bed.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/simulation.h"
#include "io/config.h"

namespace sid {

struct LiggghtsImpactDeck {
  double v0 = 0;                      // piston speed along +x (m/s)
  double strip_x = 0;                 // piston strip: centre x below this (m, absolute)
  double raft_z = 0;                  // floor raft: centre z below this (m, absolute)
  std::vector<double> strip_density;  // per atom type (1, 2, ...): the strip's new density; empty = unchanged
  bool keep_spins = true;             // false: spins zeroed (in the exported data file)
  bool frozen_group_exists = false;   // the set-up already defines group `frozen` and `fix freezer`
  std::uint64_t start_step = 0;       // sid's step counter at the start (LIGGGHTS' reset_timestep)
  std::uint64_t dump_every = 1;       // the dump pair every this many steps (sid's sensor sampling)
  std::uint64_t end_step = 0;         // `run ${end_step} upto`: sid's time or step limit
};

// The deck's parameters for the run that `cfg` describes on the state `sim` (cfg.impact must be set).
LiggghtsImpactDeck liggghts_impact_deck(const RunConfig& cfg, const Simulation& sim);

// The commands after the set-up: reset_timestep, zero velocities, run 1, freeze the raft, launch the strip
// (density ratio), the dump pair into post/ and post_computes/, run to end_step (a variable: -var end_step
// N).
std::string liggghts_impact_commands(const LiggghtsImpactDeck& deck);

}  // namespace sid
