// PHYSICS.md V3: elastic normal impact of a base sphere on a same-material `zlo` plane (m* = m, R* = R).
#include <gtest/gtest.h>

#include <cstdio>

#include "support/base_case.h"
#include "support/collision_probe.h"

using namespace sid;
namespace probe = sid::test::collision;

namespace {

struct V3Case {
  double v;
  double delta_max, force_max, duration;  // PHYSICS.md V3 analytic values (= LIGGGHTS)
};

void check_elastic_wall(const V3Case& c, double steps_per_contact) {
  const MaterialTable mt({test::base_species()}, test::bare_interaction(1.0));
  const double R = 1.25e-3, m = test::base_mass();
  const probe::HertzImpact h = probe::hertz_impact(mt.pair(0, 0).E_eff, R, m, c.v);
  EXPECT_NEAR(h.delta_max, c.delta_max, 1e-6 * c.delta_max);
  EXPECT_NEAR(h.force_max, c.force_max, 1e-6 * c.force_max);
  EXPECT_NEAR(h.duration, c.duration, 1e-6 * c.duration);

  const double dt = c.duration / steps_per_contact;
  const probe::ImpactResult r = probe::wall_impact(mt, 0, c.v, dt, c.v * 10.37 * dt, true);
  ASSERT_TRUE(r.ended);
  EXPECT_NEAR(r.duration, c.duration, 2e-3 * c.duration);
  EXPECT_NEAR(r.force_max, c.force_max, 1e-3 * c.force_max);
  EXPECT_NEAR(r.delta_max, c.delta_max, 1e-3 * c.delta_max);
  EXPECT_NEAR(r.cor, 1.0, 1e-4);
  EXPECT_LT(r.energy_drift, 1e-4);
  std::printf("V3 v=%g dt=tau/%g: tau=%.7e F_max=%.7e delta_max=%.7e COR=%.8f drift=%.3e\n", c.v,
              steps_per_contact, r.duration, r.force_max, r.delta_max, r.cor, r.energy_drift);
}

}  // namespace

const V3Case kAt1{1.0, 1.341042e-4, 0.1906453, 3.947056e-4};
const V3Case kAt10{10.0, 8.461405e-4, 3.021525, 2.490424e-4};

// The V3 tolerances (as V2) are stated for dt <= tau/200; tau/2000 is the fine-step check.
TEST(WallImpact, ElasticAt1msCoarseStep) {
  check_elastic_wall(kAt1, 200);
}
TEST(WallImpact, ElasticAt1msFineStep) {
  check_elastic_wall(kAt1, 2000);
}
TEST(WallImpact, ElasticAt10msCoarseStep) {
  check_elastic_wall(kAt10, 200);
}
TEST(WallImpact, ElasticAt10msFineStep) {
  check_elastic_wall(kAt10, 2000);
}

// The wall is the grain material: a rigid wall (E* = E/(1 - nu^2)) would shorten the contact by 2^{-2/5}.
TEST(WallImpact, SameMaterialWallIsNotRigid) {
  const MaterialTable mt({test::base_species()}, test::bare_interaction(1.0));
  EXPECT_NEAR(mt.pair(0, 0).E_eff, 5e6 / (2 * (1 - 0.2 * 0.2)), 1e-9 * 5e6);
}
