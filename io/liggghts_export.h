#pragma once
// `sid export-liggghts`: the initial state of a sid run as a LIGGGHTS data file plus an input deck with the
// same material, walls, gravity, time step, skin and freeze group, so the identical bed runs in LIGGGHTS 3.8.
#include <string>

#include "engine/simulation.h"
#include "io/config.h"

namespace sid {

// Writes DIR/bed.data and DIR/in.sid (run it with `liggghts -in in.sid` from DIR; it ends with `run 0`
// and a full-precision dump of the step-0 forces, dump0.txt, for comparison with `sid run` at 0 steps).
// With an [impact] table also DIR/in.impact: the same set-up, then the impact experiment and the decks' dump
// pair into DIR/post and DIR/post_computes (io/liggghts_impact_deck.h).
void export_liggghts(const std::string& dir, const RunConfig& cfg, const Simulation& sim);

}  // namespace sid
