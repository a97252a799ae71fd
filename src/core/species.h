#pragma once
#include <string>
#include <vector>

namespace sid {

// One grain material (a LIGGGHTS atom type). SI units.
struct Species {
  std::string name;
  double radius = 1.25e-3;        // m (default radius for generators; data files carry their own)
  double density = 2500.0;        // kg/m^3
  double youngs_modulus = 5.0e6;  // Pa
  double poisson_ratio = 0.2;     // -
};

// How long a pair's (or a grain-mover contact's) tangential and rolling springs live
// (docs/liggghts-semantics.md).
enum class HistoryMode {
  kContact,   // reset in the force pass that finds the pair separated: independent of skin and list schedule
  kLiggghts,  // LIGGGHTS 3.8.0: kept while listed; carried at a rebuild only if touching at the build
};

// Contact parameters shared by every species pair (LIGGGHTS peratomtypepair tables with one value).
struct InteractionParams {
  double restitution = 0.55;                // e, (0.05, 1]
  double friction = 1.0;                    // mu
  double rolling_friction = 0.8;            // mu_r, multiplies R* (dimensionless)
  double rolling_damping = 2.0;             // eta_r, fraction of critical rolling damping
  double cohesion_energy_density = 1000.0;  // k_c, Pa (SJKR)
  bool torsion = true;                      // twisting resisted for particle pairs (torsionTorque on)
  HistoryMode history = HistoryMode::kContact;
};

}  // namespace sid
