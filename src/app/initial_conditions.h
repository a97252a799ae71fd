#pragma once
// What a run does to its particles before the first step: the [[set]] operations, and the time-step check
// at the start speed.
#include <string>

#include "decomposition/communicator.h"
#include "engine/simulation.h"
#include "io/config.h"

namespace sid {

// Applies every [[set]] to the owned particles it selects; warns (rank 0) about one that selects nothing.
void apply_sets(const RunConfig& cfg, Simulation& sim, Communicator& comm);

// Fills cfg.impact_speed when it is not given (the fastest grain, or the free-fall speed over the box
// height), then checks the time step against the shortest Hertz contact at that speed: throws a ConfigError
// above 2 %, returns a warning above 1 %.
std::string check_start_timestep(RunConfig& cfg, const Simulation& sim, Communicator& comm, double r_min);

// After the setup pass of a new run: the deepest grain-grain overlap as a fraction of the smaller radius.
// Above [run] max_start_overlap it is a ConfigError naming the pair (ids), the overlap and the key: grains
// placed into each other fly apart at meters per second. Settled beds start near 1e-3, impact states below ~0.1.
void check_start_overlaps(const RunConfig& cfg, const Simulation& sim, Communicator& comm);

}  // namespace sid
