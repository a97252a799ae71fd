#include "theory/sound_speed.h"

#include <cmath>

#include "theory/material_relations.h"
#include "theory/overlap_depth.h"

namespace sid::theory {

double sound_speed_from_overlap(double youngs_modulus, double poisson_ratio, double density, double radius,
                                double initial_overlap) {
  const double m = particle_mass(radius, density);
  const double spring =
      youngs_modulus * std::sqrt(2.0 * radius) / (3.0 * (1.0 - poisson_ratio * poisson_ratio));
  return std::sqrt(3.0) / 2.0 * std::sqrt(spring / m * std::sqrt(initial_overlap) * 6.0 * radius * radius);
}

double sound_speed_at_depth(double youngs_modulus, double poisson_ratio, double density, double radius,
                            double packing_fraction, double gravity, double depth) {
  const double f0 = overburden_force(density, packing_fraction, depth, radius, gravity);
  const double d0 = paper_initial_overlap(youngs_modulus, poisson_ratio, radius, f0);
  return sound_speed_from_overlap(youngs_modulus, poisson_ratio, density, radius, d0);
}

double sound_speed_depth_average(double youngs_modulus, double poisson_ratio, double density, double radius,
                                 double packing_fraction, double gravity, double channel_depth) {
  return 6.0 / 7.0 *
         sound_speed_at_depth(youngs_modulus, poisson_ratio, density, radius, packing_fraction, gravity,
                              channel_depth);
}

}  // namespace sid::theory
