#pragma once
// One parameter set of the paper's closed-form predictions. Defaults are the paper's base case with
// v0 = 10 m/s, phi = 0.62 and theta = 1 degree (Table "loft depth"). SI units; the angle is in radians here
// (the command line takes degrees).
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sid::theory {

struct Parameters {
  double youngs_modulus = 5e6;                        // E [Pa]
  double poisson_ratio = 0.2;                         // nu [-]
  double density = 2500.0;                            // rho [kg/m^3]
  double radius = 1.25e-3;                            // R [m]
  double piston_velocity = 10.0;                      // v0 [m/s]
  double packing_fraction = 0.62;                     // phi [-]
  double gravity = 1.625;                             // g [m/s^2], lunar
  double friction = 1.0;                              // mu [-]
  double cohesion_energy_density = 1000.0;            // k_c [Pa]
  double scaling_coefficient = 7.3e-3;                // C_1 [-]
  double wavefront_angle = std::numbers::pi / 180.0;  // theta [rad]
};

// A named parameter as the command line sees it: value_cli * cli_to_si is the SI field.
struct ParameterInfo {
  std::string_view name;
  std::string_view cli_unit;
  std::string_view symbol;
  std::string_view meaning;
  double Parameters::*member;
  double cli_to_si;
};

// All parameters, in the order of the list.
std::span<const ParameterInfo> parameter_table();
// The entry called name, or nullptr.
const ParameterInfo* find_parameter(std::string_view name);
// Value of p's field in command-line units.
double cli_value(const Parameters& p, const ParameterInfo& info);

// Every reason p is not physical, each naming the parameter (empty when p is valid).
std::vector<std::string> validate(const Parameters& p);

}  // namespace sid::theory
