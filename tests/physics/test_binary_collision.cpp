// PHYSICS.md V2: head-on elastic Hertz collision of two identical base spheres.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/base_case.h"
#include "support/collision_probe.h"

using namespace sid;
namespace probe = sid::test::collision;

namespace {

struct V2Case {
  double v_rel;
  double delta_max, force_max, duration;  // PHYSICS.md V2 analytic values (= LIGGGHTS at dt = 1e-8)
};

void check_elastic_pair(const V2Case& c, double steps_per_contact) {
  const MaterialTable mt({test::base_species()}, test::bare_interaction(1.0));
  const double R = 1.25e-3, m = test::base_mass();
  const probe::HertzImpact h = probe::hertz_impact(mt.pair(0, 0).E_eff, R / 2, m / 2, c.v_rel);
  // Our closed form reproduces the document's numbers (they are printed to 7 digits).
  EXPECT_NEAR(h.delta_max, c.delta_max, 1e-6 * c.delta_max);
  EXPECT_NEAR(h.force_max, c.force_max, 1e-6 * c.force_max);
  EXPECT_NEAR(h.duration, c.duration, 1e-6 * c.duration);

  const double dt = c.duration / steps_per_contact;
  // A gap that closes mid-step, so the interpolated contact start is exercised.
  const probe::ImpactResult r = probe::pair_impact(mt, c.v_rel, dt, c.v_rel * 10.37 * dt, true);
  ASSERT_TRUE(r.ended);
  EXPECT_NEAR(r.duration, c.duration, 2e-3 * c.duration);
  EXPECT_NEAR(r.force_max, c.force_max, 1e-3 * c.force_max);
  EXPECT_NEAR(r.delta_max, c.delta_max, 1e-3 * c.delta_max);
  EXPECT_NEAR(r.cor, 1.0, 1e-4);
  EXPECT_LT(r.energy_drift, 1e-4);
  std::printf("V2 v_rel=%g dt=tau/%g: tau=%.7e F_max=%.7e delta_max=%.7e COR=%.8f drift=%.3e steps=%llu\n",
              c.v_rel, steps_per_contact, r.duration, r.force_max, r.delta_max, r.cor, r.energy_drift,
              static_cast<unsigned long long>(r.steps));
}

}  // namespace

const V2Case kAt10{10.0, 7.366081e-4, 1.735410, 2.168040e-4};
const V2Case kAt1{1.0, 1.167445e-4, 0.1094970, 3.436112e-4};

// The V2 tolerances are stated for dt <= tau/200; tau/2000 is the fine-step check.
TEST(BinaryCollision, ElasticHeadOnAt10msCoarseStep) {
  check_elastic_pair(kAt10, 200);
}
TEST(BinaryCollision, ElasticHeadOnAt10msFineStep) {
  check_elastic_pair(kAt10, 2000);
}
TEST(BinaryCollision, ElasticHeadOnAt1msCoarseStep) {
  check_elastic_pair(kAt1, 200);
}
TEST(BinaryCollision, ElasticHeadOnAt1msFineStep) {
  check_elastic_pair(kAt1, 2000);
}

// The paper's dt = 1e-6 on the exact in.binary geometry (centres at -/+1.3 mm): LIGGGHTS gave
// tau = 2.168016e-4, F_max = 1.735389, COR = 1.000001.
TEST(BinaryCollision, ElasticHeadOnAtPaperTimestepMatchesLiggghts) {
  const MaterialTable mt({test::base_species()}, test::bare_interaction(1.0));
  const probe::ImpactResult r = probe::pair_impact(mt, 10.0, 1e-6, 2.6e-3 - 2.5e-3, true);
  ASSERT_TRUE(r.ended);
  // Same integrator and contact law as LIGGGHTS, so the discretisation error itself must match: 1e-5
  // relative (the document's LIGGGHTS-vs-analytic agreement at this dt), COR to the printed digit.
  EXPECT_NEAR(r.duration, 2.168016e-4, 1e-5 * 2.168016e-4);
  EXPECT_NEAR(r.force_max, 1.735389, 1e-5 * 1.735389);
  EXPECT_NEAR(r.cor, 1.000001, 2e-6);
  EXPECT_LT(r.energy_drift, 1e-4);
  std::printf("V2 paper dt: tau=%.7e F_max=%.7e COR=%.8f drift=%.3e\n", r.duration, r.force_max, r.cor,
              r.energy_drift);
}
