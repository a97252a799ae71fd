#include "theory/wavefront_force.h"

#include <cmath>

namespace sid::theory {

double pal_peak_force(double mass, double effective_modulus, double effective_radius, double impact_speed) {
  const double v3 = impact_speed * impact_speed * impact_speed;
  return kPalCoefficient *
         std::pow(mass * mass * mass * effective_modulus * effective_modulus * effective_radius * v3 * v3,
                  0.2);
}

double energy_peak_force(double stiffness, double mass, double impact_speed) {
  return stiffness * std::pow(1.25 * mass * impact_speed * impact_speed / stiffness, 0.6);
}

double wavefront_force_3d(double scaling_coefficient, double stiffness, double mass, double impact_speed) {
  return scaling_coefficient * energy_peak_force(stiffness, mass, impact_speed);
}

}  // namespace sid::theory
