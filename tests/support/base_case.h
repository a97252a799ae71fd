#pragma once
// The paper's base material (PHYSICS.md section 0) and small scene builders for tests.
#include <cmath>

#include "core/material_table.h"
#include "engine/simulation.h"

namespace sid::test {

inline Species base_species() {
  return Species{"base", 1.25e-3, 2500.0, 5.0e6, 0.2};
}
inline double base_mass() {
  return 4.0 / 3.0 * M_PI * std::pow(1.25e-3, 3) * 2500.0;
}

// Interaction with everything off except what a test turns on.
inline InteractionParams bare_interaction(double e = 1.0) {
  InteractionParams ip;
  ip.restitution = e;
  ip.friction = 0.0;
  ip.rolling_friction = 0.0;
  ip.rolling_damping = 0.0;
  ip.cohesion_energy_density = 0.0;
  ip.torsion = true;
  return ip;
}

// A closed box without gravity or walls unless asked.
inline SimulationSettings open_box(double size, double dt, std::vector<std::string> walls = {}) {
  SimulationSettings s;
  s.domain.lo = sid::Vec3(-size, -size, -size);
  s.domain.hi = sid::Vec3(size, size, size);
  s.domain.periodic = {false, false, false};
  s.walls = std::move(walls);
  s.gravity = sid::Vec3::Zero();
  s.dt = dt;
  s.skin = 6.25e-4;
  s.lost = LostPolicy::kError;
  return s;
}

}  // namespace sid::test
