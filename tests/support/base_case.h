#pragma once
// The paper's base material (PHYSICS.md section 0) and small scene builders for tests.
#include <cmath>
#include <random>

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

// A jostling bed: 120 base grains (R 1.25 mm) on a jittered 8 x 3 x 5 lattice for a 24 x 8 x 30 mm box
// periodic in y (walls xlo xhi zlo), random velocities up to 0.4 m/s and, with `spin`, spins up to 0.4 / R.
// Ids from 1; returns the next free id.
inline std::int64_t add_jittered_lattice(Simulation& sim, unsigned seed, bool spin) {
  constexpr double R = 1.25e-3;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-5e-5, 5e-5), vel(-0.4, 0.4);
  std::int64_t id = 1;
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 8; ++i) {
        const sid::Vec3 x((i + 0.5) * 0.003 + jitter(rng), std::fmod((j + 0.5) * 0.0027 + 0.0012, 0.008),
                          0.0013 + k * 0.0026 + jitter(rng));
        const sid::Vec3 v(vel(rng), vel(rng), vel(rng));
        const sid::Vec3 w = spin ? sid::Vec3(sid::Vec3(vel(rng), vel(rng), vel(rng)) / R) : sid::Vec3::Zero();
        sim.add_particle(id++, 0, R, 2500, x, v, w);
      }
  return id;
}

}  // namespace sid::test
