#pragma once
// Every closed-form prediction for one parameter set, as `sid predict` reports it. SI units.
#include <optional>
#include <string>
#include <vector>

#include "theory/loft_depth.h"
#include "theory/parameters.h"

namespace sid::theory {

struct Prediction {
  Parameters inputs;
  double mass = 0;                   // m [kg]
  double E_eq = 0;                   // E* [Pa]
  double R_eff = 0;                  // R* [m]
  double k_hertz = 0;                // k = (4/3) E* sqrt(R*) [N/m^1.5]
  double c_m = 0;                    // material sound speed, eq. 7 [m/s]
  double L_e = 0;                    // elastic limit 2e-4 c_m (inferred) [m/s]
  double tau_c = 0;                  // contact time at V = v0, eq. 8 with 2.94 [s]
  double tau_c_hertz = 0;            // same with the exact Hertz constant C_H [s]
  double dt_max = 0;                 // the paper's time-step criterion, 1 % of tau_c [s]
  double channel_depth = 0;          // depth the averages use: 160 R [m]
  double delta0_floor = 0;           // delta_0 at the channel floor, eq. 4 [m]
  double delta0_floor_cohesive = 0;  // same, solved with SJKR cohesion [m]
  double c0_floor = 0;               // c0 at the channel floor, eq. 5 [m/s]
  double c0_mean = 0;                // c0 averaged continuously over 0..160 R [m/s]
  double F_p_1d = 0;                 // Pal's 1-D peak force, eq. 10 [N]
  double F_m3d = 0;                  // 3-D wavefront force, eq. 11 [N]
  double delta_m = 0;                // (F_m / k)^{2/3} [m]
  double F_c_m = 0;                  // k_c A_c(delta_m) [N]
  Solution z_LD;                     // loft depth, eq. 12 as printed
  Solution R_c;                      // critical radius, eq. 12 at z = 0
  Solution z_LD_low, z_LD_high;      // with C_1 -/+ sigma
  Solution R_c_low, R_c_high;
  Solution z_LD_no_self_weight;       // the convention of the paper's g rows
  Solution R_c_no_cohesion;           // the convention of the paper's R_c column
  std::vector<std::string> warnings;  // where a result leaves the model's assumptions
};

// Requires validate(p) to be empty.
Prediction predict(const Parameters& p);

}  // namespace sid::theory
