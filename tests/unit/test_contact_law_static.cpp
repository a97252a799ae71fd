// PHYSICS.md V1: static force laws of the kernel, no time stepping.
#include <gtest/gtest.h>

#include "physics/contact_law.h"
#include "support/base_case.h"

using namespace sid;

namespace {
PairConstants base_constants(double kc) {
  InteractionParams ip = test::bare_interaction(1.0);
  ip.cohesion_energy_density = kc;
  MaterialTable mt({test::base_species()}, ip);
  return mt.pair(0, 0);
}
}  // namespace

TEST(ContactLawStatic, PairNormalForceWithCohesionMatchesV1) {
  const PairConstants pc = base_constants(1000.0);
  const double R = 1.25e-3, m = test::base_mass();
  for (auto [delta, expected] : {std::pair{1e-5, 2.7058413e-3}, std::pair{1e-4, 8.6420710e-2}}) {
    ContactBody a{Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero(), R, m, false};
    ContactBody b{Vec3(2 * R - delta, 0, 0), Vec3::Zero(), Vec3::Zero(), R, m, false};
    ContactHistory h;
    ContactOutput out;
    ASSERT_TRUE(pair_contact(a, b, pc, true, 1e-6, h, out));
    // Force on a points along -x (away from b): repulsive magnitude is -F_x.
    EXPECT_NEAR(-out.force_i.x(), expected, 1e-7 * expected);
    // Independent closed form: k delta^{3/2} - k_c pi (R delta - delta^2/4).
    const double k = hertz_stiffness(pc.E_eff, R / 2);
    const double closed = k * std::pow(delta, 1.5) - 1000.0 * M_PI * (R * delta - delta * delta / 4);
    EXPECT_NEAR(-out.force_i.x(), closed, 1e-12 * closed);
  }
}

TEST(ContactLawStatic, WallNormalForceWithCohesionMatchesV1) {
  const PairConstants pc = base_constants(1000.0);
  const double R = 1.25e-3, m = test::base_mass();
  for (auto [delta, expected] : {std::pair{1e-5, 3.8038368e-3}, std::pair{1e-4, 1.2200761e-1}}) {
    ContactBody a{Vec3(0, 0, R - delta), Vec3::Zero(), Vec3::Zero(), R, m, false};
    ContactHistory h;
    ContactOutput out;
    ASSERT_TRUE(wall_contact(a, Vec3::Zero(), Vec3(0, 0, 1), Vec3::Zero(), pc, 1e-6, h, out));
    EXPECT_NEAR(out.force_i.z(), expected, 1e-7 * expected);
    const double closed =
        hertz_stiffness(pc.E_eff, R) * std::pow(delta, 1.5) - 1000.0 * M_PI * (2 * R * delta - delta * delta);
    EXPECT_NEAR(out.force_i.z(), closed, 1e-12 * closed);
  }
}

TEST(ContactLawStatic, DerivedConstantsOfTheBaseCase) {
  const PairConstants pc = base_constants(0.0);
  EXPECT_NEAR(pc.E_eff, 2.604167e6, 1.0);
  EXPECT_NEAR(pc.G_eff, 5.787037e5, 0.1);
  EXPECT_NEAR(hertz_stiffness(pc.E_eff, 6.25e-4), 86805.56, 0.01);
  EXPECT_NEAR(hertz_stiffness(pc.E_eff, 1.25e-3), 122761.59, 0.01);
  EXPECT_NEAR(restitution_beta(0.5), -0.215454, 1e-6);
  EXPECT_NEAR(restitution_beta(0.55), -0.186943, 1e-6);
  EXPECT_NEAR(test::base_mass(), 2.045308e-5, 1e-11);
}

TEST(ContactLawStatic, MonodisperseSjkrAreaEqualsPaperForm) {
  const double R = 1.25e-3;
  for (double delta : {1e-7, 1e-5, 3e-4}) {
    const double r = 2 * R - delta;
    // The product form cancels at small delta: round-off is ~1e-12 relative there.
    EXPECT_NEAR(sjkr_area_pair(r, R, R), M_PI * (R * delta - delta * delta / 4), 1e-9 * M_PI * R * delta);
  }
}

TEST(ContactLawStatic, NoContactWhenSeparated) {
  const PairConstants pc = base_constants(1000.0);
  const double R = 1.25e-3, m = test::base_mass();
  ContactBody a{Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero(), R, m, false};
  ContactBody b{Vec3(2 * R, 0, 0), Vec3::Zero(), Vec3::Zero(), R, m, false};  // exactly touching: no contact
  ContactHistory h;
  ContactOutput out;
  EXPECT_FALSE(pair_contact(a, b, pc, true, 1e-6, h, out));
}

// PHYSICS.md V1, tangential half: a pair at delta = 2e-5 m sheared at a constant relative tangential speed
// 1e-3 m/s with mu = 10 (no slip). Without damping the stored xi grows by exactly v_t dt per step and
// |F_t| = k_t xi with k_t = 8 G* sqrt(R* delta) = 517.6083 N/m.
TEST(ContactLawStatic, TangentialSpringMatchesV1) {
  InteractionParams ip = test::bare_interaction(1.0);
  ip.friction = 10.0;
  const PairConstants pc = MaterialTable({test::base_species()}, ip).pair(0, 0);
  const double R = 1.25e-3, m = test::base_mass(), delta = 2e-5, vt = 1e-3, dt = 1e-6;
  const double kt = 8 * pc.G_eff * std::sqrt(R / 2 * delta);
  EXPECT_NEAR(kt, 517.6083, 1e-4);
  ContactBody a{Vec3(0, 0, 0), Vec3(0, vt, 0), Vec3::Zero(), R, m, false};
  ContactBody b{Vec3(2 * R - delta, 0, 0), Vec3::Zero(), Vec3::Zero(), R, m, false};
  ContactHistory h;
  ContactOutput out;
  for (int k = 1; k <= 20; ++k) {  // the geometry is held fixed: xi stays in the tangent plane
    ASSERT_TRUE(pair_contact(a, b, pc, true, dt, h, out));
    EXPECT_NEAR(h.xi.y(), k * vt * dt, 1e-15 * k * vt * dt) << "step " << k;
    EXPECT_NEAR(out.force_i.y(), -kt * k * vt * dt, 1e-10 * kt * k * vt * dt) << "step " << k;
  }
}

// V1, damping on (e = 0.55): the first step's tangential force is the spring's k_t v_t dt plus the dashpot
// gamma_t v_t = 3.511783e-5 N, gamma_t = 2 sqrt(5/6) |beta| sqrt(8 G* sqrt(R* delta) m*) with m* = m_i when
// both grains are frozen (LIGGGHTS' rule, the partner tested last).
TEST(ContactLawStatic, TangentialDashpotFirstStepMatchesV1) {
  InteractionParams ip = test::bare_interaction(0.55);
  ip.friction = 10.0;
  const PairConstants pc = MaterialTable({test::base_species()}, ip).pair(0, 0);
  const double R = 1.25e-3, m = test::base_mass(), delta = 2e-5, vt = 1e-3, dt = 1e-8;
  ContactBody a{Vec3(0, 0, 0), Vec3(0, vt, 0), Vec3::Zero(), R, m, true};
  ContactBody b{Vec3(2 * R - delta, 0, 0), Vec3::Zero(), Vec3::Zero(), R, m, true};
  ContactHistory h;
  ContactOutput out;
  ASSERT_TRUE(pair_contact(a, b, pc, true, dt, h, out));
  const double kt = 8 * pc.G_eff * std::sqrt(R / 2 * delta);
  const double dashpot = -out.force_i.y() - kt * vt * dt;
  EXPECT_NEAR(dashpot, 3.511783e-5, 1e-6 * 3.511783e-5);
  const double beta = restitution_beta(0.55);
  const double closed = 2 * std::sqrt(5.0 / 6.0) * std::fabs(beta) * std::sqrt(kt * m) * vt;
  EXPECT_NEAR(dashpot, closed, 1e-10 * closed);
}
