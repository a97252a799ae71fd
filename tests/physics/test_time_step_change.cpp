// A time step changed between steps (sid prepare steps once landed at a longer dt): the clock goes on from
// the change, and velocity Verlet stays exact for a grain in free fall (constant force) across it. A run that
// never changes dt keeps time = step dt bit for bit.
#include <gtest/gtest.h>

#include "engine/simulation.h"
#include "support/base_case.h"

using namespace sid;

namespace {

Simulation falling_grain(double dt) {
  SimulationSettings st = test::open_box(0.05, dt);
  st.gravity = Vec3(0, 0, -1.625);
  Simulation sim(st, MaterialTable({test::base_species()}, test::bare_interaction()));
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
