// A time step changed between steps (sid prepare steps once landed at a longer dt): the clock goes on from
// the change, and velocity Verlet stays exact for a grain in free fall (constant force) across it. A run that
// never changes dt keeps time = step dt bit for bit.
#include <gtest/gtest.h>

#include "engine/simulation.h"
#include "support/base_case.h"

using namespace sid;

namespace {

Simulation empty_box(double dt) {
  SimulationSettings st = test::open_box(0.05, dt);
  st.gravity = Vec3(0, 0, -1.625);
  return Simulation(st, MaterialTable({test::base_species()}, test::bare_interaction()));
}

Simulation falling_grain(double dt) {
  Simulation sim = empty_box(dt);
  sim.add_particle(1, 0, 1.25e-3, 2500, Vec3(0, 0, 0), Vec3(0.3, 0, 0.5));
  return sim;
}

}  // namespace

TEST(TimeStepChange, ClockAndFreeFallCarryOnAcrossTheChange) {
  const double dt1 = 5.51e-6, dt2 = 8.74e-6, g = 1.625;
  Simulation sim = falling_grain(dt1);
  sim.run(1000);
  EXPECT_EQ(sim.counters().time, 1000 * dt1);
  sim.set_timestep(dt1);  // the same step: nothing changes
  sim.run(10);
  EXPECT_EQ(sim.counters().time, 1010 * dt1);
  sim.set_timestep(dt2);
  sim.run(2000);
  const double t = 1010 * dt1 + 2000 * dt2;
  EXPECT_EQ(sim.counters().step, 3010u);
  EXPECT_NEAR(sim.counters().time, t, 1e-15);
  // Constant acceleration: Verlet's kick-drift-kick is exact whatever the sequence of steps.
  const Vec3& x = sim.store().x[0];
  const Vec3& v = sim.store().v[0];
  EXPECT_NEAR(x[0], 0.3 * t, 1e-14);
  EXPECT_NEAR(x[2], 0.5 * t - 0.5 * g * t * t, 1e-14);
  EXPECT_NEAR(v[2], 0.5 - g * t, 1e-12);  // 6 000 rounded half-kicks; one step off would be 1e-5
  EXPECT_THROW(sim.set_timestep(0.0), std::invalid_argument);
}

TEST(TimeStepChange, ARestoredCheckpointKeepsTheClockOfTheChange) {
  // A checkpoint taken after the change, restored into a simulation already at the new step (so set_timestep
  // has nothing to do): it must go on exactly as the uninterrupted run.
  const double dt1 = 5.51e-6, dt2 = 8.74e-6;
  Simulation first = falling_grain(dt1);
  first.run(100);
  first.set_timestep(dt2);
  first.run(100);
  const RestartState saved = first.capture();
  Simulation second = empty_box(dt2);
  second.restore(saved);
  first.run(300);
  second.run(300);
  EXPECT_EQ(second.counters().step, first.counters().step);
  EXPECT_EQ(second.counters().time, first.counters().time);
  EXPECT_NEAR(second.counters().time, 100 * dt1 + 400 * dt2, 1e-15);
  EXPECT_EQ(second.store().x[0], first.store().x[0]);
  EXPECT_EQ(second.store().v[0], first.store().v[0]);
}
