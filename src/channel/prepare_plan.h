#pragma once
// The numbers of a preparation, derived once from its recipe, materials and bed: time step, fill speed,
// settling criteria, damping, floor raft. docs/preparation.md explains each choice.
#include <cstdint>
#include <vector>

#include "channel/prepare_spec.h"
#include "core/domain.h"
#include "core/material_table.h"
#include "core/species.h"

namespace sid {

struct PreparePlan {
  double speed = 0;                 // start speed of the fill column (m/s), scaled with R
  double gravity = 0;               // |g| (m/s^2)
  double dt = 0;                    // time step of the falling fill (s)
  double dt_rest = 0;               // time step once the bed has landed: fill rest, relax, settle (s)
  double height = 0;                // target bed height: the box height (m)
  double shave_z = 0;               // grains above it are removed after the fill (m)
  double gamma = 0;                 // viscous damping of the settle stage (N s/m), LIGGGHTS fix viscous
  double v_tol = 0;                 // settled: grains faster than this (m/s) ...
  double ke_tol = 0;                // ... mean kinetic energy per grain below this (J) ...
  double unbalanced_tol = 0;        // ... and sum |F_net| / sum m g below this
  double fill_unbalanced_tol = 0;   // the fill ends once landed and sum |F_net| / sum m g is below this
  double relax_unbalanced_tol = 0;  // a resettle's relax ends when sum |F_net| / sum m g is below this
  std::uint64_t zero_every = 0;     // settle block: velocities zeroed after each
  std::uint64_t fill_block = 0;     // fill block: steps between landing checks
  std::uint64_t max_steps = 0;      // per stage; reaching it is an error
  double raft = 0;                  // frozen floor layer thickness (m)
  double r_max = 0;                 // the bed's largest grain radius (m): measurement bins scale with it
};

// `dt_given` > 0 keeps that time step throughout; otherwise 1.5 % of the shortest Hertz contact of both
// materials at the fill's arrival speed, and once landed at a tenth of it (or the settling speed scale for a
// resettle, both stages). r_min / r_max: the bed's grain radii.
PreparePlan plan_preparation(const PrepareSpec& P, const std::vector<Species>& species, const Domain& d,
                             double gravity, const MaterialTable& fill_mt, const MaterialTable& final_mt,
                             int wall_species, double r_min, double r_max, double dt_given);

// Fill material of a recipe: the final interaction with the recipe's friction, rolling and restitution.
InteractionParams fill_interaction(const InteractionParams& final_ip, const FillRecipe& fill);

}  // namespace sid
