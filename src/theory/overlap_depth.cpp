#include "theory/overlap_depth.h"

#include <cmath>
#include <numbers>

#include "theory/root_find.h"

namespace sid::theory {

namespace {

// Largest root of g(d) = k d^{3/2} - kc A(d) - F. g is convex with g(0) = -F <= 0, so it has exactly one
// positive root; g < 0 between 0 and that root. Double up from the cohesionless overlap to bracket it.
double largest_root(double force, double stiffness, const ScalarFunction& cohesion) {
  const auto g = [&](double d) { return stiffness * d * std::sqrt(d) - cohesion(d) - force; };
  const double start = std::max(hertz_overlap(force, stiffness), 1e-300);
  const auto hi = expand_until([&](double d) { return g(d) > 0; }, start, 2.0, 1e300);
  if (!hi) return -1.0;
  double lo = *hi / 2;
  while (lo > 1e-300 && g(lo) > 0) lo /= 2;
  if (g(lo) > 0) return 0.0;  // no load and no attraction: the root is delta = 0
  const auto root = bisect(g, lo, *hi);
  return root ? *root : -1.0;
}

}  // namespace

double overburden_force(double density, double packing_fraction, double depth, double radius,
                        double gravity) {
  return density * packing_fraction * depth * std::numbers::pi * radius * radius * gravity;
}

double hertz_overlap(double force, double stiffness) {
  return std::cbrt((force / stiffness) * (force / stiffness));
}

double paper_initial_overlap(double youngs_modulus, double poisson_ratio, double radius, double overburden) {
  const double inner = 3.0 * (1.0 - poisson_ratio * poisson_ratio) * overburden / (4.0 * youngs_modulus);
  return 2.0 * std::cbrt(inner * inner) / std::cbrt(radius);
}

double sjkr_area_pair(double radius, double overlap) {
  return std::numbers::pi * (radius * overlap - overlap * overlap / 4.0);
}

double sjkr_area_wall(double radius, double overlap) {
  return std::numbers::pi * (2.0 * radius * overlap - overlap * overlap);
}

double cohesive_force(double cohesion_energy_density, double area) {
  return cohesion_energy_density * area;
}

double cohesive_pair_overlap(double force, double stiffness, double cohesion_energy_density, double radius) {
  if (cohesion_energy_density == 0.0) return hertz_overlap(force, stiffness);
  return largest_root(force, stiffness,
                      [&](double d) { return cohesion_energy_density * sjkr_area_pair(radius, d); });
}

double cohesive_wall_overlap(double force, double wall_stiffness, double cohesion_energy_density,
                             double radius) {
  if (cohesion_energy_density == 0.0) return hertz_overlap(force, wall_stiffness);
  return largest_root(force, wall_stiffness,
                      [&](double d) { return cohesion_energy_density * sjkr_area_wall(radius, d); });
}

}  // namespace sid::theory
