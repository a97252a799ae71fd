// PHYSICS.md V8: a settled vertical column of 40 base spheres on the zlo wall, overlap versus depth (paper
// eqs. 3-4, plus SJKR cohesion), set up as physics/liggghts_checks/in.stack: spheres touching exactly along
// z, lunar gravity, e = 0.5, dt = 1e-6, 0.6 s with fix viscous 5e-3, then 0.1 s free.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sensors/diagnostics.h"
#include "support/base_case.h"
#include "support/probe_v6_v10.h"

using namespace sid;

namespace {

constexpr int kN = 40;
constexpr double kR = 1.25e-3, kG = 1.625;

SimulationSettings column_settings(double viscous) {
  SimulationSettings s = test::floor_box(0.005, 0.2, 1e-6, 5e-4);  // the deck's box and skin
  s.gravity = Vec3(0, 0, -kG);
  s.viscous = viscous;
  return s;
}

InteractionParams column_interaction(double kc) {
  InteractionParams ip;  // as in.stack: mu 1, mu_r 0.8, eta_r 2, torsion on
  ip.restitution = 0.5;
  ip.friction = 1.0;
  ip.rolling_friction = 0.8;
  ip.rolling_damping = 2.0;
  ip.cohesion_energy_density = kc;
  return ip;
}

void check_column(double kc, const double (&table_um)[9]) {
  const MaterialTable mt({test::base_species()}, column_interaction(kc));
  // Phase 1: settle with viscous damping (the column's lowest mode is almost undamped by contact damping).
  Simulation settle(column_settings(5e-3), mt);
  for (int i = 0; i < kN; ++i) settle.add_particle(i + 1, 0, kR, 2500.0, Vec3(0, 0, kR + i * 2 * kR));
  settle.run(600000);
  // Phase 2 (LIGGGHTS: unfix visc; run 100000) in a fresh Simulation from the settled state. This loses no
  // contact history: the column is exactly on the z axis with zero spin, so every xi and M_h is exactly 0,
  // which the checks below make sure of. A fresh setup force pass is what LIGGGHTS' second `run` does too.
  Simulation sim(column_settings(0.0), mt);
  {
    const ParticleStore& s = settle.store();
    for (std::size_t i = 0; i < s.n_owned(); ++i) {
      ASSERT_EQ(s.x[i].x(), 0.0);
      ASSERT_EQ(s.x[i].y(), 0.0);
      ASSERT_TRUE(s.w[i].isZero(0));
      sim.add_particle(s.id[i], 0, s.radius[i], 2500.0, s.x[i], s.v[i], s.w[i]);
    }
  }
  sim.run(100000);

  const EnergyReport er = energy_report(sim);
  const double ke = er.kinetic_translational + er.kinetic_rotational;
  std::printf("V8 k_c = %g: final KE %.3e J\n", kc, ke);
  // LIGGGHTS reaches 5e-27 J; a 1e-4 overlap error would carry ~1e-14 J of oscillation energy.
  EXPECT_LT(ke, 1e-20);

  std::vector<double> z(kN);
  const ParticleStore& s = sim.store();
  for (int id = 1; id <= kN; ++id) z[id - 1] = s.x[test::index_of(s, id)].z();
  ASSERT_TRUE(std::is_sorted(z.begin(), z.end()));

  const PairConstants& pc = mt.pair(0, 0);
  const double m = test::base_mass();
  const double kpp = hertz_stiffness(pc.E_eff, kR / 2), kpw = hertz_stiffness(pc.E_eff, kR);
  auto pair_law = [&](double d) { return kpp * d * std::sqrt(d) - kc * M_PI * (kR * d - d * d / 4); };
  auto wall_law = [&](double d) { return kpw * d * std::sqrt(d) - kc * M_PI * (2 * kR * d - d * d); };
  const int table_j[8] = {1, 2, 3, 5, 10, 20, 30, 39};
  int t = 0;
  double worst = 0;  // largest relative overlap error over all 39 pair contacts
  for (int c = 0; c < kN - 1; ++c) {
    const int j = kN - 1 - c;  // spheres above the contact between c+1 and c+2
    const double d = 2 * kR - (z[c + 1] - z[c]);
    const double expected = test::solve_increasing(pair_law, j * m * kG, kR);
    EXPECT_NEAR(d, expected, 1e-4 * expected) << "k_c " << kc << " j " << j;
    worst = std::max(worst, std::fabs(d / expected - 1));
    if (t < 8 && j == table_j[7 - t]) {
      std::printf("V8 k_c = %g: j %2d delta %.5f um (solved %.5f, table %.5f)\n", kc, j, d * 1e6,
                  expected * 1e6, table_um[7 - t]);
      // The solver itself against the table, to half a unit of its last digit (1e-5 um).
      EXPECT_NEAR(expected * 1e6, table_um[7 - t], 5.01e-6) << "j " << j;
      ++t;
    }
  }
  const double dw = kR - z[0];
  const double expected_w = test::solve_increasing(wall_law, kN * m * kG, kR);
  std::printf("V8 k_c = %g: wall delta %.5f um (solved %.5f, table %.5f); worst pair error %.2e\n", kc,
              dw * 1e6, expected_w * 1e6, table_um[8], worst);
  EXPECT_NEAR(dw, expected_w, 1e-4 * expected_w);
  EXPECT_NEAR(expected_w * 1e6, table_um[8], 5.01e-6);
}

}  // namespace

// k_c = 0: the paper's eq. 4 (Hertz overlap under j m g).
TEST(Column, SettledOverlapsWithoutCohesion) {
  const double table[9] = {0.52728, 0.83701, 1.09679, 1.54178, 2.44743, 3.88505, 5.09085, 6.06391, 4.89485};
  check_column(0.0, table);
}

// k_c = 1 kPa: Hertz minus SJKR pull balances j m g.
TEST(Column, SettledOverlapsWithCohesion) {
  const double table[9] = {0.54988, 0.86529, 1.12906, 1.57991, 2.49527, 3.94513, 5.15952, 6.13877, 4.99040};
  check_column(1000.0, table);
}
