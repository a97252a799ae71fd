// The pair pass has a path for monodisperse beds (radius and mass set once per pass, issue 13) beside the
// general one that gathers them per pair. Both must give the same bits: the same jostling bed (walls, a
// periodic seam, cohesion, rolling resistance) is run once as it is and once with one extra grain of
// another density far above it, which touches nothing but sends the whole pass down the general path.
#include <gtest/gtest.h>

#include "engine/simulation.h"
#include "support/base_case.h"

using namespace sid;

namespace {

constexpr double kR = 1.25e-3;

// 120 grains on a jittered lattice in a 24 x 8 x 30 mm box (periodic in y, walls xlo xhi zlo), random
// velocities; `odd_grain` adds a denser grain of the same radius near the top.
Simulation make_bed(bool odd_grain) {
  SimulationSettings st = test::open_box(0.03, 1e-6, {"xlo", "xhi", "zlo"});
  st.domain.hi = Vec3(0.024, 0.008, 0.03);
  st.domain.periodic = {false, true, false};
  st.gravity = Vec3(0, 0, -9.81);
  st.skin = 0.5 * kR;
  Simulation sim(st, MaterialTable({test::base_species()}, InteractionParams{}));  // cohesion and rolling on
  const std::int64_t id = test::add_jittered_lattice(sim, 11, true);
  if (odd_grain) sim.add_particle(id, 0, kR, 2600, Vec3(0.012, 0.004, 0.028), Vec3::Zero());
  return sim;
}

}  // namespace

TEST(PairPassPaths, MonodisperseShortcutGivesTheGeneralPathsBits) {
  Simulation same = make_bed(false), general = make_bed(true);
  for (int n = 0; n < 2000; ++n) {
    same.step();
    general.step();
  }
  ASSERT_TRUE(same.neighbors().same_grains);
  ASSERT_FALSE(general.neighbors().same_grains);
  ASSERT_GT(same.counters().rebuilds, 1u) << "the bed should rebuild its lists during the run";
  const ParticleStore &a = same.store(), &b = general.store();
  std::size_t compared = 0;
  for (std::size_t i = 0; i < a.n_owned(); ++i)
    for (std::size_t k = 0; k < b.n_owned(); ++k) {
      if (b.id[k] != a.id[i]) continue;
      ++compared;
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(a.x[i][c], b.x[k][c]) << "grain " << a.id[i];
        EXPECT_EQ(a.v[i][c], b.v[k][c]) << "grain " << a.id[i];
        EXPECT_EQ(a.w[i][c], b.w[k][c]) << "grain " << a.id[i];
      }
    }
  EXPECT_EQ(compared, a.n_owned());
  EXPECT_EQ(same.counters().last.contacts, general.counters().last.contacts);
}
