#include "theory/contact_time.h"

#include <cmath>
#include <numbers>

#include "theory/material_relations.h"

namespace sid::theory {

double hertz_contact_time_constant() {
  // Beta-function form of the integral, so the constant carries full double precision.
  return 0.8 * std::sqrt(std::numbers::pi) * std::tgamma(0.4) / std::tgamma(0.9);
}

double hertz_max_overlap(double effective_mass, double effective_modulus, double effective_radius,
                         double approach_speed) {
  const double v = approach_speed;
  return std::pow(15.0 * effective_mass * v * v / (16.0 * effective_modulus * std::sqrt(effective_radius)),
                  0.4);
}

double hertz_max_force(double effective_mass, double effective_modulus, double effective_radius,
                       double approach_speed) {
  const double d = hertz_max_overlap(effective_mass, effective_modulus, effective_radius, approach_speed);
  return hertz_stiffness(effective_modulus, effective_radius) * d * std::sqrt(d);
}

double contact_time(double effective_mass, double effective_modulus, double effective_radius,
                    double approach_speed, double prefactor) {
  constexpr double kRatio = 16.0 / 15.0;
  const double M = effective_mass, E = effective_modulus;
  return prefactor * std::pow(M * M / (kRatio * kRatio * E * E * effective_radius * approach_speed), 0.2);
}

double paper_contact_time(double effective_mass, double effective_modulus, double effective_radius,
                          double approach_speed) {
  return contact_time(effective_mass, effective_modulus, effective_radius, approach_speed,
                      kPaperContactTimePrefactor);
}

double hertz_contact_time(double effective_mass, double effective_modulus, double effective_radius,
                          double approach_speed) {
  return contact_time(effective_mass, effective_modulus, effective_radius, approach_speed,
                      hertz_contact_time_constant());
}

}  // namespace sid::theory
