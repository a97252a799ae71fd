// Frozen movers (the paper's driven floor) must not force neighbor rebuilds (issue 2, item 4). LIGGGHTS
// counts them in its skin/2 criterion and rebuilds everything every skin / (2 v0 dt) steps (~31 at 10 m/s).
#include <gtest/gtest.h>

#include "app/simulation.h"
#include "support/base_case.h"

using namespace sid;

namespace {

struct Drive {
  std::uint64_t rebuilds = 0;
  double travelled = 0, speed = 0, raft_drift = 0;
};

// A frozen raft of 40 stationary spheres along x, a frozen mover sliding through it at v0, and a free sphere
// resting on the raft's far end: only the mover moves fast.
Drive slide(bool movers_trigger_rebuild, double v0, int steps) {
  const double R = 1.25e-3;
  SimulationSettings st = test::open_box(0.1, 1e-6);
  st.domain.lo = Vec3(0, -0.01, 0);
  st.domain.hi = Vec3(0.2, 0.01, 0.02);
  st.walls = {"zlo"};
  st.gravity = Vec3(0, 0, -1.625);
  st.movers_trigger_rebuild = movers_trigger_rebuild;
  Simulation sim(st, MaterialTable({test::base_species()}, InteractionParams{}));
  for (int k = 0; k < 40; ++k)
    sim.add_particle(k + 1, 0, R, 2500, Vec3(R + 2 * R * k, 0, R), Vec3::Zero(), Vec3::Zero(), true);
  sim.add_particle(100, 0, R, 2500, Vec3(0.5 * R, 0, 1.2 * R), Vec3(v0, 0, 0), Vec3::Zero(), true);
  sim.add_particle(200, 0, R, 2500, Vec3(79 * R, 0, R + 2 * R * 0.999), Vec3::Zero(), Vec3::Zero(), false);
  sim.setup();
  const std::uint64_t r0 = sim.counters().rebuilds;
  sim.run(steps);
  Drive d;
  d.rebuilds = sim.counters().rebuilds - r0;
  const auto& s = sim.store();
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (s.id[i] == 100) {
      d.travelled = s.x[i].x() - 0.5 * R;
      d.speed = s.v[i].x();
    }
    if (s.id[i] == 1) d.raft_drift = (s.x[i] - Vec3(R, 0, R)).norm();
  }
  return d;
}

}  // namespace

TEST(MoverRebuilds, SlidingMoverDoesNotForceRebuilds) {
  const int steps = 5000;
  const double v0 = 10.0;
  const Drive fast = slide(false, v0, steps);
  const Drive liggghts_like = slide(true, v0, steps);
  // fix freeze semantics: the mover keeps v0 exactly and passes through the frozen raft, which never moves.
  EXPECT_EQ(fast.speed, v0);
  EXPECT_NEAR(fast.travelled, v0 * steps * 1e-6, 1e-12);
  EXPECT_EQ(fast.raft_drift, 0.0);
  // LIGGGHTS' schedule: 0.05 m of travel / (skin/2 = 3.125e-4 m) = 160 rebuilds.
  EXPECT_GE(liggghts_like.rebuilds, 155u);
  // sid's: the mover is met through the cell grid every step; nothing else moves skin/2.
  EXPECT_EQ(fast.rebuilds, 0u);
}
