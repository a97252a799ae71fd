#include "theory/parameters.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace sid::theory {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

constexpr std::array<ParameterInfo, 11> kTable{{
    {"youngs_modulus", "Pa", "E", "Young's modulus of the grains", &Parameters::youngs_modulus, 1.0},
    {"poisson_ratio", "-", "nu", "Poisson's ratio", &Parameters::poisson_ratio, 1.0},
    {"density", "kg/m^3", "rho", "grain (solid) density", &Parameters::density, 1.0},
    {"radius", "m", "R", "grain radius (monodisperse)", &Parameters::radius, 1.0},
    {"piston_velocity", "m/s", "v0", "impact speed driving the wave", &Parameters::piston_velocity, 1.0},
    {"packing_fraction", "-", "phi", "bulk packing fraction of the bed", &Parameters::packing_fraction, 1.0},
    {"gravity", "m/s^2", "g", "gravitational acceleration", &Parameters::gravity, 1.0},
    {"friction", "-", "mu", "sliding friction coefficient", &Parameters::friction, 1.0},
    {"cohesion_energy_density", "Pa", "k_c", "SJKR cohesion energy density",
     &Parameters::cohesion_energy_density, 1.0},
    {"scaling_coefficient", "-", "C_1", "3-D wavefront force coefficient (eq. 11)",
     &Parameters::scaling_coefficient, 1.0},
    {"wavefront_angle", "deg", "theta", "wavefront inclination (eq. 12)", &Parameters::wavefront_angle,
     kDegree},
}};

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::span<const ParameterInfo> parameter_table() {
  return kTable;
}

const ParameterInfo* find_parameter(std::string_view name) {
  for (const auto& info : kTable)
    if (info.name == name) return &info;
  return nullptr;
}

double cli_value(const Parameters& p, const ParameterInfo& info) {
  return p.*info.member / info.cli_to_si;
}

std::vector<std::string> validate(const Parameters& p) {
  std::vector<std::string> errors;
  // One rule per parameter; the message quotes the value in command-line units.
  const auto check = [&](std::string_view name, bool ok, std::string_view rule) {
    const ParameterInfo* info = find_parameter(name);
    const double v = cli_value(p, *info);
    if (!std::isfinite(v) || !ok)
      errors.push_back(std::string(name) + " must be " + std::string(rule) + " (got " + fmt(v) + ")");
  };
  check("youngs_modulus", p.youngs_modulus > 0, "> 0 Pa");
  check("poisson_ratio", p.poisson_ratio > -1.0 && p.poisson_ratio < 0.5, "in (-1, 0.5)");
  check("density", p.density > 0, "> 0 kg/m^3");
  check("radius", p.radius > 0, "> 0 m");
  check("piston_velocity", p.piston_velocity > 0, "> 0 m/s");
  check("packing_fraction", p.packing_fraction > 0 && p.packing_fraction < 1, "in (0, 1)");
  check("gravity", p.gravity >= 0, ">= 0 m/s^2");
  check("friction", p.friction >= 0, ">= 0");
  check("cohesion_energy_density", p.cohesion_energy_density >= 0, ">= 0 Pa");
  check("scaling_coefficient", p.scaling_coefficient > 0, "> 0");
  check("wavefront_angle", p.wavefront_angle >= 0 && p.wavefront_angle <= 90 * kDegree, "in [0, 90] degrees");
  return errors;
}

}  // namespace sid::theory
