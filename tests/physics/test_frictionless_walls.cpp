// The resettle's frictionless walls (docs/preparation.md, issue 15): a grain sliding on a wall feels no
// tangential force while the walls are frictionless, the Coulomb cap mu F_n with the ordinary table, and
// grain pairs keep their friction either way.
#include <gtest/gtest.h>

#include "physics/contact_law.h"
#include "support/base_case.h"

using namespace sid;

namespace {

// A base grain pressed 1e-5 m into the floor, sliding along x at 1 cm/s for `steps` steps of 1e-6 s.
ContactOutput slide(const PairConstants& pc, int steps) {
  const double R = 1.25e-3, m = test::base_mass();
  const Vec3 x(0, 0, R - 1e-5), v(0.01, 0, 0), nw(0, 0, 1);
  ContactHistory h;
  ContactOutput out;
  for (int k = 0; k < steps; ++k)
    EXPECT_TRUE(
        wall_contact_state(x, v, Vec3::Zero(), R, m, Vec3::Zero(), nw, Vec3::Zero(), pc, 1e-6, h, out));
  return out;
}

}  // namespace

TEST(FrictionlessWalls, NoTangentialForceOnTheWallsOnly) {
  InteractionParams ip = test::bare_interaction(0.5);
  ip.friction = 1.0;
  const MaterialTable mt({test::base_species()}, ip);
  const MaterialTable fw = mt.with_frictionless_walls();
  EXPECT_FALSE(mt.frictionless_walls());
  EXPECT_TRUE(fw.frictionless_walls());
  EXPECT_EQ(fw.pair(0, 0).friction, 1.0);  // grains keep theirs
  EXPECT_EQ(fw.wall(0, 0).friction, 0.0);
  EXPECT_EQ(fw.wall(0, 0).E_eff, mt.wall(0, 0).E_eff);
  const ContactOutput a = slide(mt.wall(0, 0), 2000), b = slide(fw.wall(0, 0), 2000);
  // 20 um of slip, a spring that holds mu F_n / k_t ~ 7.5 um: the frictional wall slides at its cap.
  EXPECT_NEAR(-a.force_i[0], a.normal_force, 1e-9 * a.normal_force);
  EXPECT_EQ(b.force_i[0], 0.0);
  EXPECT_EQ(b.force_i[1], 0.0);
  EXPECT_DOUBLE_EQ(b.force_i[2], a.force_i[2]);
}
