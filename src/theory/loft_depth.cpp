#include "theory/loft_depth.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "theory/material_relations.h"
#include "theory/overlap_depth.h"
#include "theory/root_find.h"
#include "theory/wavefront_force.h"

namespace sid::theory {

namespace {

constexpr double kPi = std::numbers::pi;

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

double vertical_factor(const Parameters& p) {
  return p.friction * std::sin(p.wavefront_angle);
}

std::string no_vertical_force_reason() {
  return "no lofting: mu sin(theta) = 0 (friction or wavefront angle is zero), so the wavefront has no "
         "vertical component in eq. 12";
}

}  // namespace

LoftBalance loft_balance(const Parameters& p, double depth, LoftConvention convention) {
  LoftBalance b;
  const double R = p.radius;
  const double m = particle_mass(R, p.density);
  const double k = pair_hertz_stiffness(p.youngs_modulus, p.poisson_ratio, R);
  b.wavefront_force = wavefront_force_3d(p.scaling_coefficient, k, m, p.piston_velocity);
  b.overlap_max = hertz_overlap(b.wavefront_force, k);
  const double f0 = overburden_force(p.density, p.packing_fraction, depth, R, p.gravity);
  b.overlap_initial = paper_initial_overlap(p.youngs_modulus, p.poisson_ratio, R, f0);
  if (convention.cohesion) {
    b.cohesion_max = cohesive_force(p.cohesion_energy_density, sjkr_area_pair(R, b.overlap_max));
    b.cohesion_initial = cohesive_force(p.cohesion_energy_density, sjkr_area_pair(R, b.overlap_initial));
  }
  b.lift = vertical_factor(p) * (b.wavefront_force - (b.cohesion_max - b.cohesion_initial));
  b.overburden = p.packing_fraction * kPi * R * R * depth * p.density * p.gravity;
  b.self_weight = convention.self_weight ? 4.0 / 3.0 * kPi * R * R * R * p.density * p.gravity : 0.0;
  return b;
}

Solution loft_depth(const Parameters& p, LoftConvention convention) {
  if (vertical_factor(p) <= 0) return {std::nullopt, no_vertical_force_reason()};
  const auto f = [&](double z) { return loft_balance(p, z, convention).residual(); };
  const LoftBalance surface = loft_balance(p, 0.0, convention);
  const double R = p.radius;
  const double load_per_depth = p.packing_fraction * kPi * R * R * p.density * p.gravity;
  if (load_per_depth <= 0) {
    if (surface.residual() > 0)
      return {std::nullopt, "no finite loft depth: with gravity = 0 nothing holds the grains down"};
    return {std::nullopt, "no lofting: the cohesion term outweighs the wavefront force at the surface"};
  }
  // The lift can never exceed mu sin(theta) (F_m + k_c pi R^2) (A_c <= pi R^2), so below this depth the
  // overburden wins for sure and every crossing lies above it.
  const double lift_bound =
      vertical_factor(p) * (surface.wavefront_force + p.cohesion_energy_density * kPi * R * R);
  const double z_max = 1.01 * lift_bound / load_per_depth + R;
  const double z_min = 1e-15 * z_max;
  // delta_0 ~ z^{2/3} makes the residual non-monotone near the surface when cohesion is on: take the deepest
  // crossing, not the first.
  if (const auto z = last_downcrossing_log(f, z_min, z_max)) return {*z, ""};
  if (surface.residual() > 0) {
    if (const auto z = bisect(f, 0.0, z_min)) return {*z, ""};
  }
  return {std::nullopt, "no lofting: at the surface the vertical wavefront force " + fmt(surface.lift) +
                            " N does not exceed the grain's own weight " + fmt(surface.self_weight) +
                            " N (the radius is above R_c)"};
}

Solution critical_radius(const Parameters& p, LoftConvention convention) {
  if (vertical_factor(p) <= 0) return {std::nullopt, no_vertical_force_reason()};
  const auto f = [&](double radius) {
    Parameters q = p;
    q.radius = radius;
    return loft_balance(q, 0.0, convention).residual();
  };
  // Lift and cohesion both scale as R^2 and the weight as R^3, so f / R^2 is linear in R: one root at most.
  constexpr double kRmin = 1e-12, kRmax = 1e9;
  if (f(kRmax) > 0)
    return {std::nullopt, convention.self_weight && p.gravity > 0
                              ? "no critical radius below 1e9 m"
                              : "no finite critical radius: without the grain's own weight nothing opposes "
                                "the lift at z = 0"};
  if (const auto r = last_downcrossing_log(f, kRmin, kRmax)) return {*r, ""};
  return {std::nullopt, "no lofting at any radius: the cohesion term F_c,m exceeds the wavefront force F_m"};
}

}  // namespace sid::theory
