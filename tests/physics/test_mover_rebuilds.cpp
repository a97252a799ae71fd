// Frozen movers (the paper's driven floor) must not force neighbor rebuilds (issue 2, item 4). LIGGGHTS
// counts them in its skin/2 criterion and rebuilds everything every skin / (2 v0 dt) steps (~31 at 10 m/s).
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/simulation.h"
#include "support/base_case.h"

using namespace sid;

namespace {

struct Drive {
  std::uint64_t rebuilds = 0;
  double travelled = 0, speed = 0, raft_drift = 0;
  Vec3 struck_x = Vec3::Zero(), struck_v = Vec3::Zero(),
       struck_w = Vec3::Zero();  // grain 300, hit by the mover
};

// A frozen raft of 40 stationary spheres along x, a frozen mover sliding through it at v0, a free sphere
// resting on the raft's far end, and a free sphere resting on the raft in the mover's path (with `strike`:
// grain 300, centre 1.8 R above the mover's, so the mover strikes it from below and behind).
Drive slide(bool movers_trigger_rebuild, double v0, int steps, bool strike = false,
            HistoryMode history = HistoryMode::kContact) {
  const double R = 1.25e-3;
  SimulationSettings st = test::open_box(0.1, 1e-6);
  st.domain.lo = Vec3(0, -0.01, 0);
  st.domain.hi = Vec3(0.2, 0.01, 0.02);
  st.walls = {"zlo"};
  st.gravity = Vec3(0, 0, -1.625);
  st.movers_trigger_rebuild = movers_trigger_rebuild;
  InteractionParams ip;
  ip.history = history;
  Simulation sim(st, MaterialTable({test::base_species()}, ip));
  for (int k = 0; k < 40; ++k)
    sim.add_particle(k + 1, 0, R, 2500, Vec3(R + 2 * R * k, 0, R), Vec3::Zero(), Vec3::Zero(), true);
  sim.add_particle(100, 0, R, 2500, Vec3(0.5 * R, 0, 1.2 * R), Vec3(v0, 0, 0), Vec3::Zero(), true);
  sim.add_particle(200, 0, R, 2500, Vec3(79 * R, 0, R + 2 * R * 0.999), Vec3::Zero(), Vec3::Zero(), false);
  if (strike)
    sim.add_particle(300, 0, R, 2500, Vec3(3 * R, 0, 3 * R * 0.999), Vec3::Zero(), Vec3::Zero(), false);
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
    if (s.id[i] == 300) d.struck_x = s.x[i], d.struck_v = s.v[i], d.struck_w = s.w[i];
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

// The mover strikes grain 300 and drags it along in a long sliding, rolling contact. In the default history
// mode the springs live exactly as long as the contact, so the two rebuild schedules (sid's: none while only
// the mover moves fast; LIGGGHTS': every skin/(2 v0 dt) steps) give the same answer up to round-off. In the
// LIGGGHTS mode a spring may outlive its contact until the next rebuild, so there the schedule can matter.
TEST(MoverRebuilds, StruckGrainIndependentOfTheScheduleInContactMode) {
  const int steps = 4000;
  const double v0 = 2.0;
  const Drive a = slide(false, v0, steps, true), b = slide(true, v0, steps, true);
  EXPECT_GT(b.rebuilds, a.rebuilds + 10) << "the schedules must differ for the comparison to mean anything";
  EXPECT_GT(a.struck_v.norm(), 0.1) << "the mover must strike grain 300";
  EXPECT_GT(a.struck_x.x() - 3 * 1.25e-3, 0.1 * 1.25e-3) << "and move it";
  EXPECT_LT((a.struck_x - b.struck_x).norm(), 1e-9 * 1.25e-3);
  EXPECT_LT((a.struck_v - b.struck_v).norm(), 1e-9 * a.struck_v.norm());
  EXPECT_LT((a.struck_w - b.struck_w).norm(), 1e-9 * a.struck_w.norm());
  const Drive c = slide(false, v0, steps, true, HistoryMode::kLiggghts);
  const Drive d = slide(true, v0, steps, true, HistoryMode::kLiggghts);
  std::printf(
      "struck grain: rebuilds %llu vs %llu; |dv| between schedules %.3e m/s (contact mode), %.3e m/s "
      "(liggghts mode), |v| %.4f m/s\n",
      static_cast<unsigned long long>(a.rebuilds), static_cast<unsigned long long>(b.rebuilds),
      (a.struck_v - b.struck_v).norm(), (c.struck_v - d.struck_v).norm(), a.struck_v.norm());
}
