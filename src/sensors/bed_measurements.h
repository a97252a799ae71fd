#pragma once
// Measurements of a settled bed on one rank's part: contact overlaps by depth (delta0(z)) and settling
// indicators. Sums are returned per bin so ranks can add them up.
#include <vector>

#include "engine/simulation.h"

namespace sid {

struct OverlapBins {
  double bin = 0;             // depth bin width (m); bin k covers depths [k bin, (k + 1) bin)
  std::vector<double> sum;    // sum of overlaps of touching grain pairs whose midpoint falls in the bin (m)
  std::vector<double> count;  // number of such pairs
  // Vertical normal stress carried by the grain contacts with midpoints in the bin and in [x_lo, x_hi]:
  // sum f_z l_z over those contacts (N m, Love-Weber); divide by the bin volume for sigma_zz (Pa).
  std::vector<double> stress_zz;
  std::vector<double> stress_xx;        // the same sum of f_x l_x: the lateral stress the bed locks in
  std::vector<double> stress_zz_whole;  // sum f_z l_z over the whole channel length (end walls included)
  double x_lo = 0, x_hi = 0;
};

// Every touching grain pair counted once over all ranks (by the rank owning its lower-id grain); depth is
// measured down from `surface` (m) at the pair midpoint. Wall contacts are left out (the floor is frozen).
OverlapBins pair_overlaps_by_depth(const Simulation& sim, double surface, double bin, int bins, double x_lo,
                                   double x_hi);

// The stress state of a bed in n horizontal bands between floor and top (equal heights), from the contacts of
// the middle half [x_lo, x_hi]: sums of f_z l_z and f_x l_x per band (N m), and the weight of the grains
// above each band's midpoint over the whole channel (N). Per rank: sum over ranks before use.
struct StressBands {
  std::vector<double> stress_zz, stress_xx, weight_above;
};
StressBands stress_bands(const Simulation& sim, double floor, double top, int n, double x_lo, double x_hi);

struct SettleState {
  double max_speed = 0;    // m/s, free owned grains
  double kinetic_sum = 0;  // J, translational + rotational, free owned grains
  double free_count = 0;   // number of free owned grains
  double net_force_sum =
      0;                  // sum of |F_net| (contacts + gravity, not the viscous damping) of free grains (N)
  double weight_sum = 0;  // sum of m |g| of free grains (N): static equilibrium has net << weight
  double vz_sum = 0;      // sum of vertical velocities (m/s): a bed still compacting falls as a whole
};
SettleState settle_state(const Simulation& sim);  // forces of the last step
// Free owned grains moving faster than v.
std::int64_t count_faster(const Simulation& sim, double v);

}  // namespace sid
