// PHYSICS.md V4: with LIGGGHTS' unclamped Hertz damping the rebound/approach speed ratio equals the input e,
// for pairs and walls, at any speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/base_case.h"
#include "support/collision_probe.h"

using namespace sid;
namespace probe = sid::test::collision;

namespace {

constexpr double kR = 1.25e-3;

// Elastic Hertz contact time of the geometry: dt is set as a fraction of it.
double elastic_tau(const MaterialTable& mt, bool wall, double v) {
  const double m = test::base_mass();
  return probe::hertz_impact(mt.pair(0, 0).E_eff, wall ? kR : kR / 2, wall ? m : m / 2, v).duration;
}

probe::ImpactResult impact(const MaterialTable& mt, bool wall, double v, double dt) {
  // The gap closes mid-step so the phase of the step grid is not special.
  const double gap = v * 10.37 * dt;
  return wall ? probe::wall_impact(mt, 0, v, dt, gap) : probe::pair_impact(mt, v, dt, gap);
}

struct V4Row {
  double e;
  double cor10, cor1;    // LIGGGHTS COR (pair, dt = 1e-8) at V_rel = 10 and 1 m/s
  double tau10, tau1;    // LIGGGHTS contact time (pair)
  double fmax10, fmax1;  // LIGGGHTS peak force (pair)
};
const V4Row kTable[] = {
    {0.35, 0.349994, 0.349996, 2.51754e-4, 3.99005e-4, 1.24842, 0.0787692},
    {0.50, 0.499996, 0.499998, 2.37044e-4, 3.75691e-4, 1.31148, 0.0827481},
    {0.55, 0.549998, 0.549998, 2.33619e-4, 3.70263e-4, 1.34216, 0.0846839},
    {0.85, 0.850000, 0.850000, 2.20603e-4, 3.49632e-4, 1.58629, 0.100088},
};

// Independent 1-D replay of LIGGGHTS' Verlet (fix nve/sphere) on m* d^2(delta)/dt^2 = -F_n(delta, v_n) with
// the damping read from the half-step velocity: the discrete COR that LIGGGHTS itself produces at this dt.
double liggghts_scheme_cor(const MaterialTable& mt, double v, double dt, double phase) {
  const double m_eff = test::base_mass() / 2, R_eff = kR / 2, E = mt.pair(0, 0).E_eff;
  const double damp = mt.pair(0, 0).damping_factor;
  auto force = [&](double d, double vn) {
    if (d <= 0) return 0.0;
    const double sq = std::sqrt(R_eff * d);
    return 4.0 / 3.0 * E * sq * d - damp * std::sqrt(2.0 * E * sq * m_eff) * vn;
  };
  double d = -phase * v * dt, u = v;  // u = d(delta)/dt = -v_n
  double f = force(d, -u);
  bool started = false;
  for (int k = 0; k < 1000000; ++k) {
    u -= 0.5 * dt * f / m_eff;
    d += dt * u;
    f = force(d, -u);
    u -= 0.5 * dt * f / m_eff;
    if (d > 0) started = true;
    if (started && d <= 0) break;
  }
  return -u / v;
}

}  // namespace

// |COR - e| at dt = tau/200, pair and wall, both speeds. PHYSICS.md asks for 5e-4 here, but LIGGGHTS' own
// scheme (damping evaluated with the half-step velocity) has an O(dt) COR bias that reaches 1.0e-3 at tau/200
// for e = 0.35 (0.92e-3 for e = 0.5, 0.81e-3 for e = 0.55, depending on where the contact starts within a
// step); sid reproduces that scheme to round-off (CoarseStepIsLiggghtsScheme below). So 5e-4 is kept only
// where the scheme can meet it (e = 0.85) and 1.2e-3 bounds the scheme's bias elsewhere.
TEST(Restitution, CorEqualsInputAtCoarseStep) {
  for (const V4Row& row : kTable) {
    const MaterialTable mt({test::base_species()}, test::bare_interaction(row.e));
    const double tol = row.e >= 0.85 ? 5e-4 : 1.2e-3;
    for (bool wall : {false, true})
      for (double v : {10.0, 1.0}) {
        const probe::ImpactResult r = impact(mt, wall, v, elastic_tau(mt, wall, v) / 200);
        ASSERT_TRUE(r.ended) << "e=" << row.e << " v=" << v << " wall=" << wall;
        EXPECT_NEAR(r.cor, row.e, tol) << "e=" << row.e << " v=" << v << " wall=" << wall;
        std::printf("V4 tau/200  %s e=%.2f v=%4.1f: COR=%.6f\n", wall ? "wall" : "pair", row.e, v, r.cor);
      }
  }
}

// sid's coarse-step COR is LIGGGHTS' scheme, not a sid defect: it matches the replay for several onset
// phases.
TEST(Restitution, CoarseStepIsLiggghtsScheme) {
  for (const V4Row& row : kTable) {
    const MaterialTable mt({test::base_species()}, test::bare_interaction(row.e));
    const double v = 1.0, dt = elastic_tau(mt, false, v) / 200;
    for (double phase : {0.1, 0.37, 0.6, 0.85}) {
      const probe::ImpactResult r = probe::pair_impact(mt, v, dt, v * (10.0 + phase) * dt);
      ASSERT_TRUE(r.ended);
      // Two-body vs reduced one-body arithmetic differ only by round-off.
      EXPECT_NEAR(r.cor, liggghts_scheme_cor(mt, v, dt, phase), 1e-9) << "e=" << row.e << " " << phase;
    }
  }
}

// |COR - e| < 1e-4 at dt = tau/2000, pair and wall; the pair's COR, contact time and peak force also match
// the LIGGGHTS table (run at dt = 1e-8) within 1e-4 and the V2 tolerances.
TEST(Restitution, CorEqualsInputAtFineStepAndPairMatchesLiggghts) {
  for (const V4Row& row : kTable) {
    const MaterialTable mt({test::base_species()}, test::bare_interaction(row.e));
    for (bool wall : {false, true})
      for (double v : {10.0, 1.0}) {
        const probe::ImpactResult r = impact(mt, wall, v, elastic_tau(mt, wall, v) / 2000);
        ASSERT_TRUE(r.ended);
        EXPECT_NEAR(r.cor, row.e, 1e-4) << "e=" << row.e << " v=" << v << " wall=" << wall;
        if (!wall) {
          const double lig_cor = v == 10.0 ? row.cor10 : row.cor1;
          const double tau = v == 10.0 ? row.tau10 : row.tau1, fmax = v == 10.0 ? row.fmax10 : row.fmax1;
          EXPECT_NEAR(r.cor, lig_cor, 1e-4) << "e=" << row.e << " v=" << v;
          EXPECT_NEAR(r.duration, tau, 2e-3 * tau) << "e=" << row.e << " v=" << v;
          EXPECT_NEAR(r.force_max, fmax, 1e-3 * fmax) << "e=" << row.e << " v=" << v;
        }
        std::printf("V4 tau/2000 %s e=%.2f v=%4.1f: COR=%.6f tau=%.6e F_max=%.6e\n", wall ? "wall" : "pair",
                    row.e, v, r.cor, r.duration, r.force_max);
      }
  }
}

// LIGGGHTS wall at e = 0.55, 1 m/s: 0.549998 (wall and pair damped ODEs have the same dimensionless form).
TEST(Restitution, WallMatchesLiggghtsAt1ms) {
  const MaterialTable mt({test::base_species()}, test::bare_interaction(0.55));
  const probe::ImpactResult r = impact(mt, true, 1.0, elastic_tau(mt, true, 1.0) / 2000);
  ASSERT_TRUE(r.ended);
  EXPECT_NEAR(r.cor, 0.549998, 1e-4);
}

// The paper's dt = 1e-6 on the exact in.binary geometry (centres -/+1.3 mm): LIGGGHTS 0.549875 at 10 m/s and
// 0.550158 at 1 m/s. Same integrator, so the dt error must match LIGGGHTS' to 1e-4.
TEST(Restitution, PaperTimestepMatchesLiggghts) {
  const MaterialTable mt({test::base_species()}, test::bare_interaction(0.55));
  for (auto [v, expected] : {std::pair{10.0, 0.549875}, std::pair{1.0, 0.550158}}) {
    const probe::ImpactResult r = probe::pair_impact(mt, v, 1e-6, 2.6e-3 - 2 * kR);
    ASSERT_TRUE(r.ended);
    EXPECT_NEAR(r.cor, expected, 1e-4) << "v=" << v;
    std::printf("V4 paper dt v=%4.1f: COR=%.6f (LIGGGHTS %.6f)\n", v, r.cor, expected);
  }
}

// The paper's SJKR cohesion (k_c = 1 kPa), e = 0.55: LIGGGHTS 0.548920 at 1 m/s and 0.547254 at 0.1 m/s
// (cohesion only matters at low speed). The deck's dt is not recorded: at tau/2000 the document's ~2e-4
// applies; at LIGGGHTS' usual dt = 1e-8 on the in.binary geometry the printed digits should be reproduced.
TEST(Restitution, CohesionLowersCorLikeLiggghts) {
  InteractionParams ip = test::bare_interaction(0.55);
  ip.cohesion_energy_density = 1000.0;
  const MaterialTable mt({test::base_species()}, ip);
  for (auto [v, expected] : {std::pair{1.0, 0.548920}, std::pair{0.1, 0.547254}}) {
    const probe::ImpactResult r = impact(mt, false, v, elastic_tau(mt, false, v) / 2000);
    ASSERT_TRUE(r.ended);
    EXPECT_NEAR(r.cor, expected, 2e-4) << "v=" << v;
    const probe::ImpactResult fine = probe::pair_impact(mt, v, 1e-8, 2.6e-3 - 2 * kR);
    ASSERT_TRUE(fine.ended);
    EXPECT_NEAR(fine.cor, expected, 2e-6) << "v=" << v;
    std::printf("V4 cohesion v=%4.1f: COR=%.7f (tau/2000) %.7f (dt=1e-8), LIGGGHTS %.6f\n", v, r.cor,
                fine.cor, expected);
  }
}

// The V4 table itself, at LIGGGHTS' dt = 1e-8 on the in.binary geometry: COR to the printed 6 digits, contact
// time and peak force to 1e-5 (the decks' output sampling and 6-digit printing).
TEST(Restitution, PairMatchesLiggghtsTableAtItsTimestep) {
  for (const V4Row& row : kTable) {
    const MaterialTable mt({test::base_species()}, test::bare_interaction(row.e));
    for (double v : {10.0, 1.0}) {
      const probe::ImpactResult r = probe::pair_impact(mt, v, 1e-8, 2.6e-3 - 2 * kR);
      ASSERT_TRUE(r.ended);
      const double cor = v == 10.0 ? row.cor10 : row.cor1;
      const double tau = v == 10.0 ? row.tau10 : row.tau1, fmax = v == 10.0 ? row.fmax10 : row.fmax1;
      EXPECT_NEAR(r.cor, cor, 2e-6) << "e=" << row.e << " v=" << v;
      EXPECT_NEAR(r.duration, tau, 1e-5 * tau) << "e=" << row.e << " v=" << v;
      EXPECT_NEAR(r.force_max, fmax, 1e-5 * fmax) << "e=" << row.e << " v=" << v;
      std::printf("V4 dt=1e-8 pair e=%.2f v=%4.1f: COR=%.7f tau=%.7e F_max=%.7e\n", row.e, v, r.cor,
                  r.duration, r.force_max);
    }
  }
}
