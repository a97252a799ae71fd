#pragma once
// The grains a preparation starts from: the fill lattice of a new channel, a bed to resettle with the new
// material, or the stage checkpoint of a stopped preparation.
#include <cstdint>
#include <vector>

#include "app/start_state.h"
#include "channel/channel_fill.h"
#include "channel/prepare_plan.h"

namespace sid {

// Number fraction per species of the fill (the first species alone unless [prepare] fractions is given).
std::vector<double> fill_fractions(const RunConfig& cfg);
// Largest and smallest radius of the species the fill uses.
void fill_radii(const RunConfig& cfg, double& r_min, double& r_max);

// Places this rank's grains and returns the global count: the resumed state when `resumed` is non-null,
// else the fill lattice `lat` (empty `from`), else the bed `from` with the densities and material of the
// config (a material swap). The settle stage's settings are applied by the stage itself.
std::int64_t place_prepare_start(Simulation& sim, const DomainExchange& ex, const RunConfig& cfg,
                                 const PreparePlan& plan, const FillLattice& lat, StartState& from,
                                 const StartState* resumed, const MaterialTable& final_mt);

}  // namespace sid
