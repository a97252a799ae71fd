// PHYSICS.md V5: Chung & Ooi (2011) normal-impact benchmarks, tests 1-3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/base_case.h"
#include "support/collision_probe.h"

using namespace sid;
namespace probe = sid::test::collision;

namespace {

double sphere_mass(const Species& s) {
  return 4.0 / 3.0 * M_PI * std::pow(s.radius, 3) * s.density;
}

struct Expected {
  double delta_max, force_max, duration;
};

// The document prints 5 significant digits: our closed form must reproduce them to rounding.
void expect_table(const probe::HertzImpact& h, const Expected& x) {
  EXPECT_NEAR(h.delta_max, x.delta_max, 1e-4 * x.delta_max);
  EXPECT_NEAR(h.force_max, x.force_max, 1e-4 * x.force_max);
  EXPECT_NEAR(h.duration, x.duration, 1e-4 * x.duration);
}

// Test 1: two identical spheres, R = 0.01 m, +/-10 m/s (V_rel = 20), elastic.
void check_test1(const Species& sp, const Expected& x) {
  const MaterialTable mt({sp}, test::bare_interaction(1.0));
  const double v_rel = 20.0, m = sphere_mass(sp);
  const probe::HertzImpact h = probe::hertz_impact(mt.pair(0, 0).E_eff, sp.radius / 2, m / 2, v_rel);
  expect_table(h, x);
  const double dt = h.duration / 2000;
  const probe::ImpactResult r = probe::pair_impact(mt, v_rel, dt, v_rel * 10.37 * dt, true);
  ASSERT_TRUE(r.ended);
  // V2 tolerances.
  EXPECT_NEAR(r.duration, h.duration, 2e-3 * h.duration);
  EXPECT_NEAR(r.force_max, h.force_max, 1e-3 * h.force_max);
  EXPECT_NEAR(r.delta_max, h.delta_max, 1e-3 * h.delta_max);
  EXPECT_NEAR(r.cor, 1.0, 1e-4);
  EXPECT_LT(r.energy_drift, 1e-4);
  std::printf("C&O 1 %-9s: delta_max=%.5e F_max=%.5e tau=%.5e COR=%.7f\n", sp.name.c_str(), r.delta_max,
              r.force_max, r.duration, r.cor);
}

// Test 2: sphere R = 0.1 m onto a rigid plane at 0.2 m/s, elastic. sid's walls are made of a species, so the
// "rigid" plane is a second species with the grain's nu and 1000x its E (as Yade does). Then
// E* = E/(1 - nu^2) / (1 + 1e-3), which moves delta_max and tau by (1 + 1e-3)^{2/5} - 1 = +4.0e-4 and F_max
// by -4.0e-4 relative to the rigid-plane numbers. The rigid-plane check therefore allows the V2 tolerance
// plus that 4.0e-4 shift; the finite-stiffness closed form is checked with the plain V2 tolerances.
void check_test2(const Species& sp, const Expected& rigid) {
  Species wall = sp;
  wall.name = sp.name + "-plane";
  wall.youngs_modulus = 1000.0 * sp.youngs_modulus;
  const MaterialTable mt({sp, wall}, test::bare_interaction(1.0));
  const double v = 0.2, m = sphere_mass(sp), nu = sp.poisson_ratio;
  const probe::HertzImpact hr = probe::hertz_impact(sp.youngs_modulus / (1 - nu * nu), sp.radius, m, v);
  expect_table(hr, rigid);
  const probe::HertzImpact hf = probe::hertz_impact(mt.pair(0, 1).E_eff, sp.radius, m, v);
  const double shift = std::pow(1.0 + 1e-3, 0.4) - 1.0;
  ASSERT_NEAR(hf.duration / hr.duration - 1.0, shift, 1e-9);

  const double dt = hf.duration / 2000;
  const probe::ImpactResult r = probe::wall_impact(mt, 1, v, dt, v * 10.37 * dt, true);
  ASSERT_TRUE(r.ended);
  EXPECT_NEAR(r.duration, hf.duration, 2e-3 * hf.duration);
  EXPECT_NEAR(r.force_max, hf.force_max, 1e-3 * hf.force_max);
  EXPECT_NEAR(r.delta_max, hf.delta_max, 1e-3 * hf.delta_max);
  EXPECT_NEAR(r.duration, rigid.duration, (2e-3 + shift) * rigid.duration);
  EXPECT_NEAR(r.force_max, rigid.force_max, (1e-3 + shift) * rigid.force_max);
  EXPECT_NEAR(r.delta_max, rigid.delta_max, (1e-3 + shift) * rigid.delta_max);
  EXPECT_NEAR(r.cor, 1.0, 1e-4);
  EXPECT_LT(r.energy_drift, 1e-4);
  std::printf("C&O 2 %-9s: delta_max=%.5e F_max=%.5e tau=%.5e COR=%.7f\n", sp.name.c_str(), r.delta_max,
              r.force_max, r.duration, r.cor);
}

// Test 3: sphere R = 2.5 mm onto a (same-material, as LIGGGHTS' type-1 wall) plane at 3.9 m/s. With LIGGGHTS'
// unclamped damping the output COR is the input e (V4). dt = tau/4000 rather than tau/2000: LIGGGHTS' scheme
// has an O(dt) COR bias of up to 1.3e-4 at tau/2000 for e = 0.2 (V4 test), halved here, so 1e-4 holds.
void check_test3(const Species& sp) {
  for (double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    const MaterialTable mt({sp}, test::bare_interaction(e));
    const double v = 3.9;
    const double tau = probe::hertz_impact(mt.pair(0, 0).E_eff, sp.radius, sphere_mass(sp), v).duration;
    const double dt = tau / 4000;
    const probe::ImpactResult r = probe::wall_impact(mt, 0, v, dt, v * 10.37 * dt);
    ASSERT_TRUE(r.ended) << sp.name << " e=" << e;
    EXPECT_NEAR(r.cor, e, 1e-4) << sp.name << " e=" << e;
    std::printf("C&O 3 %-9s e=%.1f: COR=%.6f\n", sp.name.c_str(), e, r.cor);
  }
}

}  // namespace

TEST(ChungOoi, Test1Glass) {
  check_test1(Species{"glass", 0.01, 2800.0, 48e9, 0.20}, {2.7411e-4, 1.0697e4, 4.0339e-5});
}
TEST(ChungOoi, Test1Limestone) {
  check_test1(Species{"limestone", 0.01, 2500.0, 20e9, 0.25}, {3.6830e-4, 7.1082e3, 5.4201e-5});
}
TEST(ChungOoi, Test2AluminiumOnRigidPlane) {
  check_test2(Species{"Al-alloy", 0.10, 2699.0, 70e9, 0.33}, {4.9302e-5, 1.1466e4, 7.2554e-4});
}
TEST(ChungOoi, Test2MagnesiumOnRigidPlane) {
  check_test2(Species{"Mg-alloy", 0.10, 1800.0, 40e9, 0.35}, {5.2123e-5, 7.2327e3, 7.6707e-4});
}
TEST(ChungOoi, Test3AluminaCorEqualsInput) {
  check_test3(Species{"Al-oxide", 2.5e-3, 4000.0, 380e9, 0.23});
}
TEST(ChungOoi, Test3CastIronCorEqualsInput) {
  check_test3(Species{"cast-iron", 2.5e-3, 7000.0, 100e9, 0.25});
}
