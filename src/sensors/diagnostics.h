#pragma once
// Global scalars of a state: energies, momentum. Sums over owned particles in a fixed order.
#include "engine/simulation.h"

namespace sid {

struct EnergyReport {
  double kinetic_translational = 0;  // J
  double kinetic_rotational = 0;     // J
  double elastic = 0;        // J, Hertz potential 2/5 k delta^{5/2} of every touching pair and wall contact
  double gravitational = 0;  // J, -m g.x
  Vec3 momentum = Vec3::Zero();  // kg m/s
  double max_overlap_ratio = 0;  // largest delta / min(R_i, R_j) over touching pairs and wall contacts
  double total() const { return kinetic_translational + kinetic_rotational + elastic + gravitational; }
};

// Non-frozen owned particles only (frozen ones are driven, not part of the dynamics).
EnergyReport energy_report(const Simulation& sim);
double max_speed(const ParticleStore& s);

}  // namespace sid
