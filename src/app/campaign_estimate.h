#pragma once
// What a campaign will cost, and how its output cadence follows the wave: the physics of each run read from
// its config (c0 of the paper's eq. 5 on its bed, the channel, the grains), the rates sid and LIGGGHTS were
// measured at, docs/scaling.md's rank model, and `sid campaign plan`'s table.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "io/campaign_file.h"

namespace sid {

// Steps the wave front takes to cross one sensor in this run on this bed: pitch / max(v0, c0) / dt, with c0
// the paper's eq. 5 at the bed's floor depth, as the impact run's automatic sensor interval
// (docs/measurements.md). The pitch is [sensors] pitch, else 4 R of the bed's first species.
double wave_crossing_steps(const ConfigFigures& run, const ConfigFigures& bed);

// Grains of a bed config before it is made: phi0 of its preset times the channel volume over the mean grain
// volume of its mixture ([prepare] fractions).
double estimated_bed_grains(const ConfigFigures& bed);

// The beds and runs with their swept values and derived cadences, grains, steps, particle-steps, core-hours
// at sid's rate (`rate` when > 0, else the median of the campaign's done runs, else docs/performance.md's)
// and at LIGGGHTS' (../shared/bench/BASELINE.md), ranks per run from docs/scaling.md's model, and disk.
void print_plan(const nlohmann::json& plan, const std::filesystem::path& dir, double rate, std::ostream& os);

}  // namespace sid
