#include "channel/prepare_plan.h"

#include <algorithm>
#include <cmath>

#include "engine/time_step.h"
#include "theory/sound_speed.h"

namespace sid {

namespace {
constexpr double kBaseRadius = 1.25e-3;  // the paper's base grain; fill speeds scale with R / kBaseRadius

// Background damping of the rest stages, m / gamma: a tall bed otherwise rings in its vertical breathing mode
// for many zeroing intervals, and a bed sinking under it creeps at ~ g tau (unbalanced force) until its
// contacts carry its weight. The time a wave takes to cross the bed, H / c0(H) (paper eq. 5 at the floor),
// balances the two: 0.021 s for the paper's 160 R bed, 0.008-0.012 s for 48-80 R ones (docs/preparation.md).
double rest_damping_time(const PrepareSpec& P, const Species& base, double height, double g) {
  const double phi = P.from.empty() ? preset_target_phi(P.preset) : 0.6;
  const double c0 = theory::sound_speed_at_depth(base.youngs_modulus, base.poisson_ratio, base.density,
                                                 base.radius, phi, g, height);
  return c0 > 0 && std::isfinite(c0) ? height / c0 : 0.01;  // no gravity: no weight to carry
}
}  // namespace

InteractionParams fill_interaction(const InteractionParams& final_ip, const FillRecipe& fill) {
  InteractionParams ip = final_ip;
  ip.friction = fill.friction;
  ip.rolling_friction = fill.rolling_friction;
  ip.restitution = fill.restitution;
  ip.rolling_damping = fill.rolling_damping;
  return ip;
}

PreparePlan plan_preparation(const PrepareSpec& P, const std::vector<Species>& species, const Domain& d,
                             double gravity, const MaterialTable& fill_mt, const MaterialTable& final_mt,
                             int wall_species, double r_min, double r_max, double dt_given) {
  PreparePlan p;
  const double base_r = species.front().radius;
  p.height = d.length(2);
  p.shave_z = d.lo[2] + p.height;
  p.speed = P.fill.speed_at_base_radius * base_r / kBaseRadius;
  p.gravity = gravity;
  const double g = gravity;
  const double fall0 =
      std::max(0.0, 0.4 * p.height);  // the column top falls about this far (phi 0.39 -> 0.6)
  const double v_check = P.from.empty() ? std::sqrt(p.speed * p.speed + 2.0 * g * fall0)
                                        : std::max(0.1, std::sqrt(2.0 * g * r_max));
  auto dt_at = [&](double v) {
    return 0.015 * std::min(min_hertz_contact_time(fill_mt, r_min, wall_species, v),
                            min_hertz_contact_time(final_mt, r_min, wall_species, v));
  };
  p.dt = dt_given > 0 ? dt_given : dt_at(v_check);
  // Landed means fewer than 1 % of the grains faster than a tenth of the arrival speed (FillStage), so the
  // rest stages step at the contact time of that speed: ~1.6x longer (t_c ~ v^-1/5). A splashed grain still
  // at the arrival speed then takes 2.4 % of its contact time per step, far inside Verlet's stability.
  p.dt_rest = dt_given > 0 ? dt_given : (P.from.empty() ? dt_at(0.1 * v_check) : p.dt);
  p.zero_every = P.zero_every > 0
                     ? P.zero_every
                     : std::max<std::uint64_t>(100, static_cast<std::uint64_t>(0.01 / p.dt_rest));
  p.fill_block = std::max<std::uint64_t>(50, static_cast<std::uint64_t>(0.002 / p.dt));
  const double m_ref = 4.0 / 3.0 * M_PI * r_max * r_max * r_max * species.front().density;
  p.v_tol = P.settle_max_speed > 0 ? P.settle_max_speed : 0.02 * std::sqrt(g * r_max);
  p.ke_tol = P.settle_mean_kinetic > 0 ? P.settle_mean_kinetic : 1e-4 * m_ref * g * r_max;
  p.unbalanced_tol = P.settle_unbalanced > 0 ? P.settle_unbalanced : 0.02;
  p.fill_unbalanced_tol = P.fill_unbalanced > 0 ? P.fill_unbalanced : 0.1;
  // The relax must end at rest, not at the fill's looser balance: a swapped bed still sinking into its new
  // overlaps is otherwise locked by the final friction with part of its weight on the end walls (issue 13).
  p.relax_unbalanced_tol = P.relax_unbalanced > 0 ? P.relax_unbalanced : p.unbalanced_tol;
  const double tau_damp =
      P.settle_damping_time >= 0 ? P.settle_damping_time : rest_damping_time(P, species.front(), p.height, g);
  p.gamma = tau_damp > 0 ? m_ref / tau_damp : 0.0;
  p.raft = P.floor_raft > 0 ? P.floor_raft : 1.6 * base_r;
  p.max_steps = P.max_steps;
  p.r_max = r_max;
  return p;
}

}  // namespace sid
