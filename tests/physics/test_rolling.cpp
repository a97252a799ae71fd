// PHYSICS.md V9: EPSD rolling resistance (Ai et al. 2011) on a flat floor and on a tilted-gravity incline,
// set up as physics/liggghts_checks/in.roll + roll.py: base sphere on the same-material zlo wall, placed at
// its static overlap under m g cos(theta), mu = 1, e = 0.55, k_c = 0, dt = 1e-6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "support/base_case.h"
#include "support/probe_v6_v10.h"

using namespace sid;

namespace {

constexpr double kR = 1.25e-3, kG = 1.625, kDt = 1e-6;

struct Trace {
  std::vector<double> t, x, vx, wy;  // sampled every `every` steps
  double t_stop = -1, x_stop = 0;    // first step with v_x <= 0 (checked every step)
  double max_abs_v_after_stop = 0;   // |v_x| after t_stop + 1 ms
};

// Static overlap of the sphere on the wall under normal load m g cos(theta).
double static_overlap(double theta) {
  const PairConstants pc = MaterialTable({test::base_species()}, InteractionParams{}).pair(0, 0);
  return std::pow(test::base_mass() * kG * std::cos(theta) / hertz_stiffness(pc.E_eff, kR), 2.0 / 3.0);
}

Trace roll(double theta_deg, double v0, double mur, double etar, double T, int every = 10) {
  const double th = theta_deg * M_PI / 180.0;
  SimulationSettings s = test::floor_box(0.5, 0.02, kDt, 5e-4);  // the deck's box (x +-0.5 m) and skin
  s.domain.lo.y() = -0.01;
  s.domain.hi.y() = 0.01;
  s.gravity = kG * Vec3(std::sin(th), 0, -std::cos(th));
  InteractionParams ip;
  ip.restitution = 0.55;
  ip.friction = 1.0;
  ip.rolling_friction = mur;
  ip.rolling_damping = etar;
  ip.cohesion_energy_density = 0.0;
  Simulation sim(s, MaterialTable({test::base_species()}, ip));
  const double d = static_overlap(th);
  // Rolling start: w_y = v0 / (R - delta/2), the contact-point lever, so the contact does not slip.
  sim.add_particle(1, 0, kR, 2500.0, Vec3(0, 0, kR - d), Vec3(v0, 0, 0), Vec3(0, v0 / (kR - d / 2), 0));
  sim.setup();
  Trace tr;
  const auto n = static_cast<std::uint64_t>(std::llround(T / kDt));
  for (std::uint64_t k = 1; k <= n; ++k) {
    sim.step();
    const ParticleStore& st = sim.store();
    const std::size_t i = test::index_of(st, 1);
    const double t = k * kDt, vx = st.v[i].x();
    if (v0 > 0 && tr.t_stop < 0 && vx <= 0) {
      tr.t_stop = t;
      tr.x_stop = st.x[i].x();
    }
    if (tr.t_stop > 0 && t > tr.t_stop + 1e-3)
      tr.max_abs_v_after_stop = std::max(tr.max_abs_v_after_stop, std::fabs(vx));
    if (k % every == 0) {
      tr.t.push_back(t);
      tr.x.push_back(st.x[i].x());
      tr.vx.push_back(vx);
      tr.wy.push_back(st.w[i].y());
    }
  }
  return tr;
}

double fit_acc(const Trace& tr, double t0, double t1) {
  std::vector<double> t, v;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= t0 && tr.t[k] <= t1) {
      t.push_back(tr.t[k]);
      v.push_back(tr.vx[k]);
    }
  return test::fit_slope(t, v);
}

}  // namespace

double flat_decel(double mur) {
  return -5.0 / 7.0 * mur * kG;
}

// Flat rolling at full mobilisation: constant torque mu_r R m g, a = -(5/7) mu_r g (fits as in roll.py).
TEST(Rolling, FlatDeceleration) {
  struct Case {
    double mur, etar, a_lig;
  };
  for (const Case c : {Case{0.8, 2.0, -0.92864}, Case{0.8, 0.0, -0.92864}, Case{0.1, 2.0, -0.11608}}) {
    const double a_pred = flat_decel(c.mur);
    const double ts = 0.05 / std::fabs(a_pred);
    const Trace tr = roll(0, 0.05, c.mur, c.etar, 0.05);
    // roll.py's window, 10-80 % of t_stop, cut at the 0.05 s the deck runs (mu_r = 0.1 stops at 0.43 s).
    const double a = fit_acc(tr, 0.1 * ts, std::min(0.8 * ts, 0.05));
    std::printf("V9 flat mu_r %.1f eta_r %.0f: a %.6f (expected %.6f, LIG %.5f)\n", c.mur, c.etar, a, a_pred,
                c.a_lig);
    EXPECT_NEAR(a, a_pred, 2e-3 * std::fabs(a_pred)) << "mu_r " << c.mur << " eta_r " << c.etar;
  }
}

// eta_r = 0: uniform deceleration to rest, x_stop = v0^2 / (2|a|), t_stop = v0/|a|; then a bounded rocking.
TEST(Rolling, FlatStopWithoutRollingDamping) {
  const double a = flat_decel(0.8), v0 = 0.05;
  const double t_pred = v0 / std::fabs(a), x_pred = v0 * v0 / (2 * std::fabs(a));
  const Trace tr = roll(0, v0, 0.8, 0.0, 0.1);
  std::printf(
      "V9 flat eta_r 0 stop: t %.6f s (expected %.6f, LIG 0.0540 at 1 ms samples), x %.6e m (expected "
      "%.6e), then max |v| %.2e m/s (LIG <= 4.3e-4 at 1 ms samples), x(0.1 s) %.6e\n",
      tr.t_stop, t_pred, tr.x_stop, x_pred, tr.max_abs_v_after_stop, tr.x.back());
  ASSERT_GT(tr.t_stop, 0);
  EXPECT_NEAR(tr.x_stop, x_pred, 1e-3 * x_pred);
  // t_stop = v0/|a|: same 0.2 % as the deceleration it follows from.
  EXPECT_NEAR(tr.t_stop, t_pred, 2e-3 * t_pred);
  // Afterwards it only rocks on the undamped EPSD spring: stays within 0.1 % of x_stop, |v| well below v0.
  EXPECT_LT(tr.max_abs_v_after_stop, 1e-3);
  EXPECT_NEAR(tr.x.back(), tr.x_stop, 1e-3 * x_pred);
}

// eta_r = 2: LIGGGHTS stops 6.6 % short (x = 1.25677e-3 m at 0.0522 s, |v| < 1.2e-5 afterwards), because the
// uncapped EPSD dashpot brakes the spin on the first steps, before the rolling spring reaches its cap. So the
// stop depends on how many steps the spring stays under the cap, including the setup force pass.
// Regression only; PHYSICS.md gives no tolerance: 0.5 % on x (the effect itself is 6.6 %), 1 % on the time
// (rerunning in.roll with output every step gives the first v <= 0 at 0.052001 s, x(0.1 s) = 1.256770e-3 m).
TEST(Rolling, FlatStopWithRollingDampingRegression) {
  const Trace tr = roll(0, 0.05, 0.8, 2.0, 0.1);
  double vmax_late = 0;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= 0.06) vmax_late = std::max(vmax_late, std::fabs(tr.vx[k]));
  std::printf(
      "V9 flat eta_r 2 stop: first v <= 0 at %.6f s (LIG 0.0522), x(0.1 s) %.6e m (LIG 1.25677e-3), "
      "max |v| after 0.06 s %.2e\n",
      tr.t_stop, tr.x.back(), vmax_late);
  EXPECT_NEAR(tr.x.back(), 1.25677e-3, 5e-3 * 1.25677e-3);
  EXPECT_NEAR(tr.t_stop, 0.0522, 1e-2 * 0.0522);
  // "at rest afterwards": from 0.06 s on (the first ms after the stop still rocks at ~1e-4 m/s).
  EXPECT_LT(vmax_late, 1.2e-5);
}

// The onset behind the eta_r = 2 stop, step by step: w_y after steps 1-5 of the flat roll (mu_r 0.8, eta_r
// 2). Not in PHYSICS.md: liggghts 3.8.0 run of tests/data/liggghts/rolling_onset/in.roll_onset (run.sh; its
// out.txt and log.lammps are committed beside it, print format %.15g). The spring stays under the cap
// (dashpot on) for 4 steps in LIGGGHTS: its setup force pass does not keep the rolling-spring increment it
// computes.
TEST(Rolling, FlatRollOnsetMatchesLiggghtsStepByStep) {
  const double w_lig[5] = {38.8950157466333, 37.8079707623946, 36.7529525350193, 35.7290294187864,
                           35.2281480835052};
  const Trace tr = roll(0, 0.05, 0.8, 2.0, 5e-6, 1);
  ASSERT_EQ(tr.wy.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    std::printf("V9 onset step %d: w_y %.13f (LIG %.13f)\n", k + 1, tr.wy[k], w_lig[k]);
    EXPECT_NEAR(tr.wy[k], w_lig[k], 1e-10 * w_lig[k]) << "step " << k + 1;
  }
}

// 30 deg, tan < mu_r and tan < mu: static; the sphere creeps by the tangential and rolling springs,
// x = F_t/k_t + c (R - delta) F_t/k_r with F_t = m g sin, c = R - delta/2.
TEST(Rolling, InclineStaticCreep) {
  const double th = 30 * M_PI / 180;
  const PairConstants pc = MaterialTable({test::base_species()}, InteractionParams{}).pair(0, 0);
  const double m = test::base_mass(), d = static_overlap(th), sq = std::sqrt(kR * d);
  const double Ft = m * kG * std::sin(th);
  const double kt = 8 * pc.G_eff * sq, kr = rolling_stiffness(4.0 / 3.0 * pc.E_eff * sq, 0.8, kR);
  const double creep = Ft / kt + (kR - d / 2) * (kR - d) * Ft / kr;
  EXPECT_NEAR(creep, 3.170285e-7, 1e-6 * 3.170285e-7);  // the closed form against PHYSICS.md's value
  const Trace tr = roll(30, 0.0, 0.8, 2.0, 0.1);
  std::printf("V9 incline 30 static: x %.10e m (expected %.10e, LIG 3.170285e-7), v %.2e\n", tr.x.back(),
              creep, tr.vx.back());
  EXPECT_NEAR(tr.x.back(), creep, 1e-3 * creep);
  EXPECT_NEAR(tr.vx.back(), 0.0, 1e-10);
}

// 45 and 50 deg roll at full rolling mobilisation, 60 deg slides (tan > (7 mu - 5 mu_r)/2 = 1.5).
TEST(Rolling, InclineRollAndSlide) {
  struct Case {
    double theta, a_lig;
    bool slide;
  };
  for (const Case c : {Case{45, 0.16405, false}, Case{50, 0.29219, false}, Case{60, 0.59479, true}}) {
    const double th = c.theta * M_PI / 180;
    const double a_pred = c.slide ? kG * (std::sin(th) - 1.0 * std::cos(th))
                                  : 5.0 / 7.0 * kG * (std::sin(th) - 0.8 * std::cos(th));
    const Trace tr = roll(c.theta, 0.0, 0.8, 2.0, 0.1);
    const double a = fit_acc(tr, 0.02, 0.1);
    const double slip = tr.vx.back() - kR * tr.wy.back();  // as roll.py measures it
    std::printf("V9 incline %2.0f: a %.6f (expected %.6f, LIG %.5f), slip at 0.1 s %.4e m/s\n", c.theta, a,
                a_pred, c.a_lig, slip);
    EXPECT_NEAR(a, a_pred, 2e-3 * a_pred) << "theta " << c.theta;
    if (c.slide) {
      // LIGGGHTS regression (no tolerance given): slip 2.06e-2 m/s at 0.1 s, to its 3 digits.
      EXPECT_NEAR(slip, 2.06e-2, 5e-5);
    } else {
      // Rolling without slip about the contact point, lever R - delta/2.
      const double lever = kR - static_overlap(th) / 2;
      EXPECT_LT(std::fabs(tr.vx.back() - lever * tr.wy.back()), 1e-4 * std::fabs(tr.vx.back()));
    }
  }
}
