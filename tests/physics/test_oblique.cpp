// PHYSICS.md V6: oblique and spinning sphere-wall impacts (Chung & Ooi tests 4 and 5, spin test, paper
// material), set up as the LIGGGHTS deck physics/liggghts_checks/in.obl + obl.py: same-material zplane wall,
// sphere released at z = 1.02 R, no gravity, dt = tau_c(v_n)/2000, (gap/v_n + 1.5 tau_c)/dt + 10 steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/base_case.h"
#include "support/probe_v6_v10.h"

using namespace sid;

namespace {

struct Rebound {
  double vx, vz, wy;  // after the impact (vz > 0 is away from the wall)
};

Rebound impact(const Species& sp, double R, const InteractionParams& ip, double vx, double vz, double wy0) {
  const double tc = test::wall_contact_time(sp, R, vz);
  const double dt = tc / 2000.0;
  const double gap = 0.02 * R;
  const auto nrun = static_cast<std::uint64_t>((gap / vz + 1.5 * tc) / dt) + 10;
  // The decks' box (+-0.05 m); the sphere travels < 3 mm during a run.
  SimulationSettings s = test::floor_box(0.05, 0.05, dt, 0.5 * R);
  Simulation sim(s, MaterialTable({sp}, ip));
  sim.add_particle(1, 0, R, sp.density, Vec3(0, 0, 1.02 * R), Vec3(vx, 0, -vz), Vec3(0, wy0, 0));
  sim.run(nrun);
  const ParticleStore& st = sim.store();
  const std::size_t i = test::index_of(st, 1);
  // The contact must be over: free flight away from the wall.
  EXPECT_GT(st.x[i].z(), R);
  return Rebound{st.v[i].x(), st.v[i].z(), st.w[i].y()};
}

InteractionParams friction_only(double e, double mu) {
  InteractionParams ip = test::bare_interaction(e);
  ip.friction = mu;
  return ip;
}

}  // namespace

// ---- V6a: Chung & Ooi test 4, alumina, 3.9 m/s at theta from the normal ----
TEST(Oblique, ChungOoiTest4Alumina) {
  const Species al{"alumina", 2.5e-3, 4000.0, 3.8e11, 0.23};
  const double R = 2.5e-3, V = 3.9, mu = 0.092, e = 0.98;
  struct Row {
    double theta, et_lig, w_lig;
  };
  const Row rows[] = {{5, 0.9494, 17.17},  {10, 0.7002, 202.6}, {15, 0.6318, 370.9}, {20, 0.6216, 503.9},
                      {25, 0.6391, 593.8}, {30, 0.6845, 614.3}, {35, 0.7398, 581.2}, {40, 0.7829, 543.5},
                      {45, 0.8178, 501.8}, {50, 0.8471, 456.2}, {60, 0.8948, 354.9}, {70, 0.9337, 242.8},
                      {80, 0.9679, 123.3}, {85, 0.9841, 61.91}};
  for (const Row& r : rows) {
    const double th = r.theta * M_PI / 180.0;
    const double vx = V * std::sin(th), vz = V * std::cos(th);
    const Rebound out = impact(al, R, friction_only(e, mu), vx, vz, 0.0);
    const double et = out.vx / vx, en = out.vz / vz;
    std::printf("V6a theta %4.0f: e_t %.5f (LIG %.4f)  w' %.3f (LIG %.4g)  vn'/vn %.6f\n", r.theta, et,
                r.et_lig, out.wy, r.w_lig, en);
    // V4: rebound ratio = e to 1e-4 at dt = tau/2000, independent of friction.
    EXPECT_NEAR(en, e, 1e-4) << "theta " << r.theta;
    if (r.theta >= 30) {
      // Rigid gross sliding (the table lists it from 30 deg, where LIGGGHTS already matches it): 0.2 %.
      const double et_rigid = 1.0 - mu * (1 + e) / std::tan(th);
      const double w_rigid = 2.5 * mu * (1 + e) * vz / R;
      EXPECT_NEAR(et, et_rigid, 2e-3 * et_rigid) << "theta " << r.theta;
      EXPECT_NEAR(out.wy, w_rigid, 2e-3 * w_rigid) << "theta " << r.theta;
    } else {
      // Stick / microslip: depends on k_t/k_n; within 1 % of LIGGGHTS at the same dt.
      EXPECT_NEAR(et, r.et_lig, 1e-2 * std::fabs(r.et_lig)) << "theta " << r.theta;
      EXPECT_NEAR(out.wy, r.w_lig, 1e-2 * std::fabs(r.w_lig)) << "theta " << r.theta;
    }
  }
}

// ---- V6b: Chung & Ooi test 5, steel and polyethylene, v_n = 5 m/s, Psi_i = v_t/(mu v_n) ----
TEST(Oblique, ChungOoiTest5SteelAndPolyethylene) {
  const double R = 0.01, mu = 0.3, vn = 5.0;
  const double psi_i[] = {0.5, 1, 2, 3, 4, 5, 6, 7, 8, 10, 14};
  struct Mat {
    Species sp;
    double psi_r[11], spin[11];
  };
  const Mat mats[] = {
      {{"steel", R, 7850.0, 2.08e11, 0.3},
       {0.471, 0.649, -0.301, -1.025, -1.416, -1.442, -0.968, 0.0175, 1.0175, 3.0175, 7.0175},
       {-0.021, -0.251, -1.641, -2.872, -3.864, -4.597, -4.972, -4.983, -4.983, -4.983, -4.983}},
      {{"polyethylene", R, 1400.0, 1.0e9, 0.4},
       {0.353, 0.403, -0.562, -1.262, -1.598, -1.534, -0.928, 0.0718, 1.0718, 3.0718, 7.0718},
       {-0.104, -0.424, -1.821, -3.030, -3.981, -4.648, -4.928, -4.928, -4.928, -4.928, -4.928}}};
  for (const Mat& mat : mats) {
    for (int k = 0; k < 11; ++k) {
      const double vx = psi_i[k] * mu * vn;
      const Rebound out = impact(mat.sp, R, friction_only(1.0, mu), vx, vn, 0.0);
      // Contact-point slip after the impact: v_x' - R w_y' (w_y > 0 moves the bottom point along -x).
      const double psi_r = (out.vx - R * out.wy) / (mu * out.vz);
      const double spin = -R * out.wy / (mu * vn);
      std::printf("V6b %-12s Psi_i %5.1f: Psi_r %8.4f (LIG %7.4f)  spin %7.4f (LIG %6.3f)\n",
                  mat.sp.name.c_str(), psi_i[k], psi_r, mat.psi_r[k], spin, mat.spin[k]);
      if (psi_i[k] >= 7) {
        // Gross sliding, e = 1: Psi_r = Psi_i - 7 within 0.1, spin = -5 within 2 % (finite-delta lever arm).
        EXPECT_NEAR(psi_r, psi_i[k] - 7.0, 0.1) << mat.sp.name << " Psi_i " << psi_i[k];
        EXPECT_NEAR(spin, -5.0, 0.02 * 5.0) << mat.sp.name << " Psi_i " << psi_i[k];
      } else {
        // Stick/microslip: 2 % of LIGGGHTS, or 0.03 absolute where that is larger (values near zero).
        EXPECT_NEAR(psi_r, mat.psi_r[k], std::max(0.02 * std::fabs(mat.psi_r[k]), 0.03))
            << mat.sp.name << " Psi_i " << psi_i[k];
        EXPECT_NEAR(spin, mat.spin[k], std::max(0.02 * std::fabs(mat.spin[k]), 0.03))
            << mat.sp.name << " Psi_i " << psi_i[k];
      }
    }
  }
}

// ---- V6c: spin test with the paper's material (exposes the uncapped onset dashpot of section 2.4) ----
TEST(Oblique, SpinningDropPaperMaterial) {
  const Species base = test::base_species();
  const double R = 1.25e-3, vn = 0.2;
  // dt = tau_c/2000 = 2.723e-7 s as the spec states (tau_c = 5.446e-4 s for m* = m, R* = R at 0.2 m/s).
  EXPECT_NEAR(test::wall_contact_time(base, R, vn), 5.446e-4, 1e-7);
  struct Row {
    double w0, vx_lig, w_lig;
  };
  const Row rows[] = {{20, 0.00661, 6.830},   {50, 0.01656, 17.037},   {200, 0.06651, 67.582},
                      {500, 0.18791, 127.49}, {2000, 0.34880, 1308.5}, {5000, 0.34701, 4312.1}};
  for (const Row& r : rows) {
    const Rebound out = impact(base, R, friction_only(0.55, 1.0), 0.0, vn, r.w0);
    std::printf("V6c w0 %5.0f: vx' %.5f (LIG %.5f)  w' %.4f (LIG %.5g)\n", r.w0, out.vx, r.vx_lig, out.wy,
                r.w_lig);
    EXPECT_NEAR(out.vx, r.vx_lig, 1e-2 * r.vx_lig) << "w0 " << r.w0;
    EXPECT_NEAR(out.wy, r.w_lig, 1e-2 * r.w_lig) << "w0 " << r.w0;
  }
}

// ---- V6d: paper material with the full model (cohesion, EPSD rolling), |v| = 1 m/s at theta ----
TEST(Oblique, PaperMaterialFullModelRegression) {
  const Species base = test::base_species();
  const double R = 1.25e-3;
  InteractionParams ip;  // the paper's: e 0.55, mu 1, mu_r 0.8, eta_r 2, k_c 1 kPa
  ip.restitution = 0.55;
  ip.friction = 1.0;
  ip.rolling_friction = 0.8;
  ip.rolling_damping = 2.0;
  ip.cohesion_energy_density = 1000.0;
  struct Row {
    double theta, et, en, rw;
  };
  const Row rows[] = {{10, -0.45956, 0.54855, -0.04628},
                      {30, -0.47607, 0.54849, -0.04888},
                      {45, -0.48001, 0.54834, -0.04986},
                      {60, +0.01377, 0.54809, +0.00043},
                      {80, +0.68890, 0.54709, +0.01127}};
  for (const Row& r : rows) {
    const double th = r.theta * M_PI / 180.0;
    const double vx = std::sin(th), vz = std::cos(th);
    const Rebound out = impact(base, R, ip, vx, vz, 0.0);
    const double et = out.vx / vx, en = out.vz / vz, rw = R * out.wy / vx;
    std::printf("V6d theta %2.0f: vt'/vt %.5f (LIG %.5f)  vn'/vn %.5f (LIG %.5f)  Rw'/vt %.5f (LIG %.5f)\n",
                r.theta, et, r.et, en, r.en, rw, r.rw);
    // 2 % of LIGGGHTS, plus half a unit of the table's last printed digit (matters only for 0.00043).
    EXPECT_NEAR(et, r.et, 0.02 * std::fabs(r.et) + 5e-6) << "theta " << r.theta;
    EXPECT_NEAR(en, r.en, 0.02 * std::fabs(r.en) + 5e-6) << "theta " << r.theta;
    EXPECT_NEAR(rw, r.rw, 0.02 * std::fabs(r.rw) + 5e-6) << "theta " << r.theta;
  }
}
