// PHYSICS.md V10: LIGGGHTS fix freeze semantics, set up as physics/liggghts_checks/in.freeze. Three base
// spheres on the x axis: #1 frozen and moving at v0 = 1 m/s (a kinematic impactor), #2 frozen at rest in #1's
// path, #3 free at rest. dt = 1e-8, 12 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/base_case.h"
#include "support/probe_v6_v10.h"

using namespace sid;

namespace {

constexpr double kR = 1.25e-3, kDt = 1e-8, kV0 = 1.0;

struct FreezeResult {
  double v3 = 0;             // #3 after the run
  double f_max = 0;          // max |F_x| on #3
  double delta_max = 0;      // max overlap of #1 and #3
  double t_contact = 0;      // #1-#3 contact duration, ends by linear interpolation of delta
  bool v1_exact = true;      // #1 kept exactly v0 (and zero spin) at every step
  bool x2_fixed = true;      // #2 never moved and kept v = 0
  bool x1_ballistic = true;  // #1 advanced by v0 dt every step (passes through #2)
};

FreezeResult run_freeze(double e) {
  SimulationSettings s;
  s.domain.lo = Vec3(-0.01, -0.01, -0.01);  // the deck's box
  s.domain.hi = Vec3(0.03, 0.01, 0.01);
  s.domain.periodic = {false, false, false};
  s.walls = {};
  s.gravity = Vec3::Zero();
  s.dt = kDt;
  s.skin = 5e-4;
  InteractionParams ip;  // as in.freeze: mu 1, mu_r 0.8, eta_r 2, no cohesion (inactive head-on)
  ip.restitution = e;
  ip.friction = 1.0;
  ip.rolling_friction = 0.8;
  ip.rolling_damping = 2.0;
  ip.cohesion_energy_density = 0.0;
  Simulation sim(s, MaterialTable({test::base_species()}, ip));
  const Vec3 x2(0.0030, 0, 0);
  sim.add_particle(1, 0, kR, 2500.0, Vec3(0, 0, 0), Vec3(kV0, 0, 0), Vec3::Zero(), true);
  sim.add_particle(2, 0, kR, 2500.0, x2, Vec3::Zero(), Vec3::Zero(), true);
  sim.add_particle(3, 0, kR, 2500.0, Vec3(0.0070, 0, 0));
  sim.setup();

  FreezeResult r;
  double prev_delta = -1, prev_x1 = 0, t_on = -1, t_off = -1;
  const auto nrun = static_cast<std::uint64_t>(std::llround(0.012 / kDt));
  for (std::uint64_t n = 1; n <= nrun; ++n) {
    sim.step();
    const ParticleStore& st = sim.store();
    const std::size_t i1 = test::index_of(st, 1), i2 = test::index_of(st, 2), i3 = test::index_of(st, 3);
    if (st.v[i1] != Vec3(kV0, 0, 0) || !st.w[i1].isZero(0)) r.v1_exact = false;
    if (st.x[i2] != x2 || !st.v[i2].isZero(0)) r.x2_fixed = false;
    if (n > 1 && std::fabs(st.x[i1].x() - prev_x1 - kV0 * kDt) > 1e-15) r.x1_ballistic = false;
    prev_x1 = st.x[i1].x();
    const double delta = 2 * kR - (st.x[i3] - st.x[i1]).norm();
    const double t = n * kDt;
    if (prev_delta <= 0 && delta > 0 && t_on < 0) t_on = t - kDt * delta / (delta - prev_delta);
    if (prev_delta > 0 && delta <= 0 && t_off < 0) t_off = t - kDt * delta / (delta - prev_delta);
    r.delta_max = std::max(r.delta_max, delta);
    r.f_max = std::max(r.f_max, std::fabs(st.f[i3].x()));
    prev_delta = delta;
    if (n == nrun) r.v3 = st.v[i3].x();
  }
  r.t_contact = t_off - t_on;
  return r;
}

}  // namespace

// e = 1: #3 leaves at 2 v0; the contact is a free sphere on an infinite-mass impactor (m* = m_3).
TEST(Frozen, MoverPassesThroughFrozenAndLaunchesFreeElastic) {
  const FreezeResult r = run_freeze(1.0);
  std::printf(
      "V10 e = 1: v3 %.9f (LIG 2.000000), F_max %.6f N (expected 0.1659664), delta_max %.6e m (expected "
      "1.540453e-4), tau %.6e s (expected 4.533977e-4)\n",
      r.v3, r.f_max, r.delta_max, r.t_contact);
  EXPECT_TRUE(r.v1_exact);
  EXPECT_TRUE(r.x1_ballistic);
  EXPECT_TRUE(r.x2_fixed);
  EXPECT_NEAR(r.v3, 2.0 * kV0, 1e-6);
  // V2's contact tolerances: F_max and delta_max 0.1 %, contact time 0.2 %.
  EXPECT_NEAR(r.f_max, 0.1659664, 1e-3 * 0.1659664);
  EXPECT_NEAR(r.delta_max, 1.540453e-4, 1e-3 * 1.540453e-4);
  EXPECT_NEAR(r.t_contact, 4.533977e-4, 2e-3 * 4.533977e-4);
}

// e = 0.55: #3 leaves at (1 + e) v0; LIGGGHTS 1.549999 at this dt.
TEST(Frozen, MoverLaunchesFreeDamped) {
  const FreezeResult r = run_freeze(0.55);
  std::printf("V10 e = 0.55: v3 %.9f (LIG 1.549999, 1+e = 1.55), F_max %.6f N, tau %.6e s\n", r.v3, r.f_max,
              r.t_contact);
  EXPECT_TRUE(r.v1_exact);
  EXPECT_TRUE(r.x1_ballistic);
  EXPECT_TRUE(r.x2_fixed);
  EXPECT_NEAR(r.v3, 1.549999, 1e-6);
}
