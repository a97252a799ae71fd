#include "theory/material_relations.h"

#include <cmath>
#include <numbers>

namespace sid::theory {

double particle_mass(double radius, double density) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
}

double effective_modulus(double youngs_modulus, double poisson_ratio) {
  return youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
}

double effective_radius(double radius) {
  return radius / 2.0;
}

double hertz_stiffness(double effective_modulus, double effective_radius) {
  return 4.0 / 3.0 * effective_modulus * std::sqrt(effective_radius);
}

double pair_hertz_stiffness(double youngs_modulus, double poisson_ratio, double radius) {
  return hertz_stiffness(effective_modulus(youngs_modulus, poisson_ratio), effective_radius(radius));
}

double material_sound_speed(double youngs_modulus, double poisson_ratio, double density) {
  const double nu = poisson_ratio;
  return std::sqrt((1.0 - nu) * youngs_modulus / ((1.0 + nu) * (1.0 - 2.0 * nu) * density));
}

double elastic_limit_speed(double material_sound_speed) {
  return kElasticLimitStrain * material_sound_speed;
}

}  // namespace sid::theory
