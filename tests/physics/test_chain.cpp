// PHYSICS.md V7: 1-D Hertz chain hit by an equal-mass striker (Nesterenko soliton, Pal et al. 2014 peak
// force), set up as physics/liggghts_checks/in.chain: 30 base spheres touching along x at rest, particle 1
// given v0, no gravity, no walls. Forces are reconstructed from the state after every step, as chain_ana*.py
// do from dumps.
// The LIGGGHTS numbers came from dumps with the default %g format (positions to 1e-7 m, every 10 steps). That
// rounding biases them: redoing this analysis on sid's state rounded the same way gives LIGGGHTS' V_s
// = 14.953 (exact: 14.914) and its dissipative peaks (exact: 0.3-0.7 % lower). The exact analysis is used
// here, and it is still within the stated tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "support/base_case.h"
#include "support/probe_v6_v10.h"

using namespace sid;

namespace {

constexpr int kN = 30;
constexpr double kR = 1.25e-3;

struct ChainResult {
  std::vector<double> peak_force;       // per contact k (0-based, between particles k+1 and k+2)
  std::vector<double> peak_time;        // s
  std::vector<double> vmax;             // per particle, m/s
  int above_1pct = 0, above_01pct = 0;  // contacts above 1 % / 0.1 % of the peak when contact 16 peaks
};

double base_k() {
  const Species b = test::base_species();
  const double Es = b.youngs_modulus / (2 * (1 - b.poisson_ratio * b.poisson_ratio));
  return 4.0 / 3.0 * Es * std::sqrt(kR / 2);
}

// Pal et al.'s peak force 0.719 (m^3 E*^2 R* v0^6)^{1/5}, m = the particle mass.
double pal_force(double v0) {
  const Species b = test::base_species();
  const double Es = b.youngs_modulus / (2 * (1 - b.poisson_ratio * b.poisson_ratio));
  const double m = test::base_mass();
  return 0.719 * std::pow(m * m * m * Es * Es * (kR / 2) * std::pow(v0, 6), 0.2);
}

// Runs until contact `last_contact` has peaked and fallen below 10 % of its peak (the wave has passed it).
// dissipative = true reconstructs F with damping and cohesion (chain_ana2.py), else F = k delta^{3/2}.
ChainResult run_chain(double v0, double dt, const InteractionParams& ip, bool dissipative, int last_contact) {
  SimulationSettings s;
  s.domain.lo = Vec3(-0.01, -0.01, -0.01);
  s.domain.hi = Vec3(0.15, 0.01, 0.01);
  s.domain.periodic = {false, false, false};
  s.walls = {};
  s.gravity = Vec3::Zero();
  s.dt = dt;
  s.skin = 8e-4;  // the deck's neighbor skin
  Simulation sim(s, MaterialTable({test::base_species()}, ip));
  for (int i = 0; i < kN; ++i)
    sim.add_particle(i + 1, 0, kR, 2500.0, Vec3(i * 0.0025, 0, 0), Vec3(i == 0 ? v0 : 0.0, 0, 0));
  sim.setup();

  const double k = base_k(), m = test::base_mass();
  const PairConstants& pc = sim.materials().pair(0, 0);
  ChainResult r;
  r.peak_force.assign(kN - 1, 0.0);
  r.peak_time.assign(kN - 1, 0.0);
  r.vmax.assign(kN, 0.0);
  double best_mid = -1;
  std::vector<double> x(kN), v(kN), F(kN - 1);
  const auto max_steps = static_cast<std::uint64_t>(0.01 / dt);
  for (std::uint64_t n = 1; n <= max_steps; ++n) {
    sim.step();
    const ParticleStore& st = sim.store();
    for (std::size_t i = 0; i < st.n_owned(); ++i) {
      x[st.id[i] - 1] = st.x[i].x();
      v[st.id[i] - 1] = st.v[i].x();
    }
    for (int c = 0; c < kN - 1; ++c) {
      const double d = 2 * kR - (x[c + 1] - x[c]);
      double f = 0;
      if (d > 0) {
        f = k * d * std::sqrt(d);
        if (dissipative) {
          const double gn = pc.damping_factor * std::sqrt(2 * pc.E_eff * std::sqrt(kR / 2 * d) * m / 2);
          f += -gn * (v[c + 1] - v[c]) - ip.cohesion_energy_density * M_PI * (kR * d - d * d / 4);
        }
      }
      F[c] = f;
      if (f > r.peak_force[c]) {
        r.peak_force[c] = f;
        r.peak_time[c] = n * dt;
      }
    }
    for (int i = 0; i < kN; ++i) r.vmax[i] = std::max(r.vmax[i], v[i]);
    // Wave shape at the instant the middle contact (index 15, chain_ana.py's N//2) is at its peak.
    if (F[kN / 2] > best_mid) {
      best_mid = F[kN / 2];
      const double fm = *std::max_element(F.begin(), F.end());
      r.above_1pct =
          static_cast<int>(std::count_if(F.begin(), F.end(), [&](double f) { return f > 0.01 * fm; }));
      r.above_01pct =
          static_cast<int>(std::count_if(F.begin(), F.end(), [&](double f) { return f > 1e-3 * fm; }));
    }
    const int lc = last_contact - 1;
    if (r.peak_force[lc] > 0.05 * pal_force(v0) && F[lc] < 0.1 * r.peak_force[lc]) break;
  }
  return r;
}

InteractionParams chain_interaction(double e, double kc) {
  InteractionParams ip;  // as in.chain: mu 1, mu_r 0.8, eta_r 2, torsion on (inactive in a straight chain)
  ip.restitution = e;
  ip.friction = 1.0;
  ip.rolling_friction = 0.8;
  ip.rolling_damping = 2.0;
  ip.cohesion_energy_density = kc;
  return ip;
}

struct Steady {
  double Fm, vm, Vs;
};

// Steady-wave numbers of an elastic run: mean peak over contacts 10-28, mean v_max over particles 11-28
// (both ends excluded: the striker transient and the free end), speed from peak times of contacts 11 -> 21
// (chain_ana.py's indices N/3 -> 2N/3).
Steady elastic_case(double v0, double dt, double Vs_lig) {
  const ChainResult r = run_chain(v0, dt, chain_interaction(1.0, 0.0), false, 28);
  const double Fp = pal_force(v0);
  Steady s{0, 0, 0};
  for (int c = 9; c <= 27; ++c) {
    EXPECT_GE(r.peak_force[c] / Fp, 0.993) << "v0 " << v0 << " contact " << c + 1;
    EXPECT_LE(r.peak_force[c] / Fp, 1.003) << "v0 " << v0 << " contact " << c + 1;
    s.Fm += r.peak_force[c] / 19;
  }
  for (int i = 10; i <= 27; ++i) {
    EXPECT_NEAR(r.vmax[i] / v0, 0.682, 0.003) << "v0 " << v0 << " particle " << i + 1;
    s.vm += r.vmax[i] / 18;
  }
  s.Vs = 2 * kR * 10 / (r.peak_time[20] - r.peak_time[10]);
  // Nesterenko's long-wave soliton from the measured F_m: V = (2/sqrt 5) c (delta_m / 2R)^{1/4}.
  const Species b = test::base_species();
  const double nu2 = 1 - b.poisson_ratio * b.poisson_ratio;
  const double c = std::sqrt(2 * b.youngs_modulus / (M_PI * b.density * nu2));
  const double dm = std::pow(s.Fm / base_k(), 2.0 / 3.0);
  const double V_lw = 2 / std::sqrt(5.0) * c * std::pow(dm / (2 * kR), 0.25);
  std::printf(
      "V7 v0 %4.1f: F_m %.6g N (F_m/F_p %.5f, LIG %.4f), contact 1 %.4f F_p, v_m/v0 %.5f, V_s %.4f m/s "
      "(LIG %.3f, long-wave %.3f), shape >1%%: %d, >0.1%%: %d\n",
      v0, s.Fm, s.Fm / Fp, v0 < 5 ? 0.9982 : 0.9980, r.peak_force[0] / Fp, s.vm / v0, s.Vs, Vs_lig, V_lw,
      r.above_1pct, r.above_01pct);
  EXPECT_NEAR(s.Vs, Vs_lig, 5e-3 * Vs_lig) << "v0 " << v0;
  EXPECT_NEAR(s.Vs, V_lw, 0.025 * V_lw) << "v0 " << v0;
  // Shape at a peak instant (LIGGGHTS: ..., 0.003, 0.254, 1, 0.238, 0.003, ...): 3 contacts > 1 %, 5 > 0.1 %.
  EXPECT_EQ(r.above_1pct, 3) << "v0 " << v0;
  EXPECT_EQ(r.above_01pct, 5) << "v0 " << v0;
  return s;
}

}  // namespace

TEST(Chain, PalForceValues) {
  EXPECT_NEAR(pal_force(1.0), 0.0930310, 1e-7);
  EXPECT_NEAR(pal_force(10.0), 1.474442, 1e-6);
}

// e = 1 at v0 = 1 (dt 1e-8) and v0 = 10 (dt 2e-9): steady peak, particle speed, wave speed, scaling.
TEST(Chain, ElasticSolitaryWave) {
  const Steady a = elastic_case(1.0, 1e-8, 14.953);
  const Steady b = elastic_case(10.0, 2e-9, 23.654);
  // Scaling F ~ v0^{6/5}, V ~ v0^{1/5}, checked as the v0 = 10 / v0 = 1 ratios against 10^{6/5} and 10^{1/5}
  // within 0.3 % (read on the exponent itself, LIGGGHTS' own speed ratio 1.5819 would be 0.4 % off).
  const double rF = b.Fm / a.Fm, rV = b.Vs / a.Vs;
  std::printf("V7 ratios: F %.5f (10^1.2 = %.5f), V %.5f (10^0.2 = %.5f; LIG 1.5819)\n", rF,
              std::pow(10, 1.2), rV, std::pow(10, 0.2));
  EXPECT_NEAR(rF, std::pow(10.0, 1.2), 3e-3 * std::pow(10.0, 1.2));
  EXPECT_NEAR(rV, std::pow(10.0, 0.2), 3e-3 * std::pow(10.0, 0.2));
}

// Paper model (e 0.55, k_c 1 kPa, mu 1, mu_r 0.8, eta_r 2, torsion on), v0 = 1, dt 1e-8: decaying peak of the
// total normal force (spring + damping + cohesion) at contacts 1, 3, ..., 23 against LIGGGHTS within 1 %.
TEST(Chain, DissipativeRegression) {
  const double lig[] = {0.929, 0.585, 0.455, 0.378, 0.325, 0.286, 0.254, 0.229, 0.208, 0.191, 0.176, 0.163};
  const ChainResult r = run_chain(1.0, 1e-8, chain_interaction(0.55, 1000.0), true, 23);
  const double Fp = pal_force(1.0);
  for (int q = 0; q < 12; ++q) {
    const int c = 2 * q;  // contact 2q+1
    std::printf("V7 dissipative contact %2d: F_peak/F_p %.4f (LIG %.3f)\n", c + 1, r.peak_force[c] / Fp,
                lig[q]);
    EXPECT_NEAR(r.peak_force[c] / Fp, lig[q], 1e-2 * lig[q]) << "contact " << c + 1;
  }
}
