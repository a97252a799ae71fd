#pragma once
// The pair contact law of contact_law.h evaluated on a batch of pairs at once, laid out as arrays of lanes so
// the compiler turns the lane loop into SIMD code (8 pairs per AVX-512 instruction, 4 with AVX2; builds
// without AVX use the scalar law instead, see force_compute.cpp). The arithmetic per lane
// is pair_contact_state's, with its branches turned into selects; tests/unit/test_contact_batch.cpp checks
// the two against each other on touching, sliding, rolling-capped, frozen and separated pairs.
#include <cmath>
#include <cstdint>

#include "core/material_table.h"
#include "physics/contact_law.h"

namespace sid {

// Lanes per batch: a multiple of every SIMD width, small enough that the batch stays in L1 (~11 kB).
inline constexpr int kPairBatch = 32;

struct PairBatch {
  // Inputs per lane (the caller gathers them): d = x_i - x_j at j's image relative to i, v_rel = v_i - v_j.
  alignas(64) double dx[kPairBatch], dy[kPairBatch], dz[kPairBatch];
  alignas(64) double vx[kPairBatch], vy[kPairBatch], vz[kPairBatch];
  alignas(64) double wix[kPairBatch], wiy[kPairBatch], wiz[kPairBatch];
  alignas(64) double wjx[kPairBatch], wjy[kPairBatch], wjz[kPairBatch];
  alignas(64) double Ri[kPairBatch], Rj[kPairBatch], mi[kPairBatch], mj[kPairBatch];
  alignas(64) double frozen_i[kPairBatch], frozen_j[kPairBatch];  // 1 or 0
  // Contact history in and out (xi, M_h), oriented from i to j.
  alignas(64) double xi0[kPairBatch], xi1[kPairBatch], xi2[kPairBatch];
  alignas(64) double mh0[kPairBatch], mh1[kPairBatch], mh2[kPairBatch];
  // Per-lane pair constants, read only by the mixed-species kernel.
  alignas(64) double E_eff[kPairBatch], G_eff[kPairBatch], damping[kPairBatch], shear_ratio[kPairBatch];
  alignas(64) double mu[kPairBatch], mu_r[kPairBatch], eta_r[kPairBatch], k_c[kPairBatch];
  // Outputs: force on i (j gets minus it), torques on i and j, F_n (no cohesion), overlap, touching.
  alignas(64) double fx[kPairBatch], fy[kPairBatch], fz[kPairBatch];
  alignas(64) double tix[kPairBatch], tiy[kPairBatch], tiz[kPairBatch];
  alignas(64) double tjx[kPairBatch], tjy[kPairBatch], tjz[kPairBatch];
  alignas(64) double normal_force[kPairBatch], overlap[kPairBatch];
  alignas(64) std::int64_t touch[kPairBatch];

  void set_constants(int l, const PairConstants& pc) {
    E_eff[l] = pc.E_eff;
    G_eff[l] = pc.G_eff;
    damping[l] = pc.damping_factor;
    shear_ratio[l] = pc.shear_damping_ratio;
    mu[l] = pc.friction;
    mu_r[l] = pc.rolling_friction;
    eta_r[l] = pc.rolling_damping;
    k_c[l] = pc.cohesion;
  }
  // Every lane's radii and masses (a monodisperse bed: set once, and pad() keeps them).
  void set_grains(double R, double m) {
    for (int l = 0; l < kPairBatch; ++l) {
      Ri[l] = Rj[l] = R;
      mi[l] = mj[l] = m;
    }
  }
  // Lanes [from, kPairBatch) become a pair far apart, so a partly filled batch runs the same SIMD code.
  // `keep_grains` keeps the lanes' radii and masses (set_grains) and sets the pair apart by more than them.
  void pad(int from, bool keep_grains = false) {
    for (int l = from; l < kPairBatch; ++l) {
      dx[l] = keep_grains ? 1.0 + 2.0 * (Ri[l] + Rj[l]) : 1.0;
      dy[l] = dz[l] = vx[l] = vy[l] = vz[l] = 0.0;
      wix[l] = wiy[l] = wiz[l] = wjx[l] = wjy[l] = wjz[l] = 0.0;
      if (!keep_grains) {
        Ri[l] = Rj[l] = 0.25;
        mi[l] = mj[l] = 1.0;
      }
      frozen_i[l] = frozen_j[l] = 0.0;
      xi0[l] = xi1[l] = xi2[l] = mh0[l] = mh1[l] = mh2[l] = 0.0;
      set_constants(l, PairConstants{1.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0});
    }
  }
};

// All lanes of b. kUniform: every lane has the constants pc (one species, or all pairs alike), else each
// lane's own. kUpdate: the step's pass (springs advance and are stored); false is LIGGGHTS' setup pass.
// kTorsion: twisting resisted ([interaction] torsion). Lanes that do not touch get touch = 0; all their other
// outputs, the history included, are meaningless (the caller keeps that pair's history as it was).
template <bool kUniform, bool kUpdate, bool kTorsion>
inline void pair_contacts(PairBatch& b, const PairConstants& pc, double dt) {
#pragma GCC ivdep
  for (int l = 0; l < kPairBatch; ++l) {
    const double E = kUniform ? pc.E_eff : b.E_eff[l];
    const double G = kUniform ? pc.G_eff : b.G_eff[l];
    const double damping = kUniform ? pc.damping_factor : b.damping[l];
    const double shear_ratio = kUniform ? pc.shear_damping_ratio : b.shear_ratio[l];
    const double mu = kUniform ? pc.friction : b.mu[l];
    const double mu_r = kUniform ? pc.rolling_friction : b.mu_r[l];
    const double eta_r = kUniform ? pc.rolling_damping : b.eta_r[l];
    const double k_c = kUniform ? pc.cohesion : b.k_c[l];

    const double d0 = b.dx[l], d1 = b.dy[l], d2 = b.dz[l];
    const double Ri = b.Ri[l], Rj = b.Rj[l], mi = b.mi[l], mj = b.mj[l];
    const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
    const double Rs = Ri + Rj;
    const bool touch = r2 < Rs * Rs;
    const double r = std::sqrt(r2);
    const double rinv = 1.0 / r;
    const double n0 = d0 * rinv, n1 = d1 * rinv, n2 = d2 * rinv;
    const double delta = Rs - r;
    const double ci = Ri - 0.5 * delta, cj = Rj - 0.5 * delta;
    const detail::HarmonicMeans hm = detail::harmonic_means(Ri, Rj, mi, mj, Rs);
    const double R_eff = hm.R_eff, I_r = hm.I_r;
    const double m_eff = b.frozen_i[l] != 0.0 ? mj : (b.frozen_j[l] != 0.0 ? mi : hm.m_harm);
    const double v0 = b.vx[l], v1 = b.vy[l], v2 = b.vz[l];
    const double vn = v0 * n0 + v1 * n1 + v2 * n2;
    const double wix = b.wix[l], wiy = b.wiy[l], wiz = b.wiz[l];
    const double wjx = b.wjx[l], wjy = b.wjy[l], wjz = b.wjz[l];
    const double ws0 = ci * wix + cj * wjx, ws1 = ci * wiy + cj * wjy, ws2 = ci * wiz + cj * wjz;
    const double nxw0 = n1 * ws2 - n2 * ws1, nxw1 = n2 * ws0 - n0 * ws2, nxw2 = n0 * ws1 - n1 * ws0;
    const double vt0 = v0 - vn * n0 + nxw0, vt1 = v1 - vn * n1 + nxw1, vt2 = v2 - vn * n2 + nxw2;

    // Hertz normal model: secant stiffness, Mindlin tangential stiffness, damping (detail::hertz_normal).
    const double sq = std::sqrt(R_eff * delta);
    const double Sn = 2.0 * E * sq;
    const double kn = 4.0 / 3.0 * E * sq;
    const double gn = damping * std::sqrt(Sn * m_eff);
    const double gt = gn * shear_ratio;
    const double kt = 8.0 * G * sq;
    const double Fn = kn * delta - gn * vn;
    // Every arm of a select is computed on all lanes first: AVX2 has no masked arithmetic, and GCC would
    // otherwise keep floating-point operations inside a branch and leave the loop scalar.
    const double lens =
        k_c * (M_PI / 4.0) * ((r - Rs) * (r + Ri - Rj) * (r - Ri + Rj) * (r + Rs)) * (rinv * rinv);
    const double Fcoh = k_c != 0.0 ? lens : 0.0;

    // Tangential history with the Coulomb cap (detail::tangential_rolling).
    const double absFn = std::fabs(Fn);
    double x0 = b.xi0[l], x1 = b.xi1[l], x2 = b.xi2[l];
    if constexpr (kUpdate) {
      x0 += vt0 * dt;
      x1 += vt1 * dt;
      x2 += vt2 * dt;
      const double rsht = x0 * n0 + x1 * n1 + x2 * n2;
      x0 -= rsht * n0;
      x1 -= rsht * n1;
      x2 -= rsht * n2;
    }
    const double ft0 = -kt * x0, ft1 = -kt * x1, ft2 = -kt * x2;
    const double cap = mu * absFn;
    const double shear2 = kt * kt * (x0 * x0 + x1 * x1 + x2 * x2);
    // Sliding implies shear2 > 0, so the scalar kernel's shear == 0 branch never applies here.
    const bool slide = shear2 > cap * cap;
    const double ratio = cap / std::sqrt(shear2);
    const double fs0 = ft0 * ratio, fs1 = ft1 * ratio, fs2 = ft2 * ratio;
    const double fd0 = ft0 - gt * vt0, fd1 = ft1 - gt * vt1, fd2 = ft2 - gt * vt2;
    const double Ft0 = slide ? fs0 : fd0;
    const double Ft1 = slide ? fs1 : fd1;
    const double Ft2 = slide ? fs2 : fd2;
    if constexpr (kUpdate) {  // the slid spring is stored; no dashpot while sliding
      const double xs0 = -fs0 / kt, xs1 = -fs1 / kt, xs2 = -fs2 / kt;
      x0 = slide ? xs0 : x0;
      x1 = slide ? xs1 : x1;
      x2 = slide ? xs2 : x2;
    }

    // EPSD rolling resistance.
    double dw0 = wix - wjx, dw1 = wiy - wjy, dw2 = wiz - wjz;
    if constexpr (!kTorsion) {
      const double wn = dw0 * n0 + dw1 * n1 + dw2 * n2;
      dw0 -= wn * n0;
      dw1 -= wn * n1;
      dw2 -= wn * n2;
    }
    const double kr = 2.25 * kn * mu_r * mu_r * R_eff * R_eff;
    const double krdt = kr * dt;
    const double M0 = b.mh0[l] + krdt * dw0, M1 = b.mh1[l] + krdt * dw1, M2 = b.mh2[l] + krdt * dw2;
    const double mag2 = M0 * M0 + M1 * M1 + M2 * M2;
    const double mmax = absFn * R_eff * mu_r;
    const bool rcap = mag2 > mmax * mmax;
    const double factor = mmax / std::sqrt(mag2);
    const double cr = eta_r * 2.0 * std::sqrt(I_r * kr);
    // Full mobilisation: capped, no damping; else the spring plus the viscous part.
    const double Mc0 = M0 * factor, Mc1 = M1 * factor, Mc2 = M2 * factor;
    const double Md0 = M0 + cr * dw0, Md1 = M1 + cr * dw1, Md2 = M2 + cr * dw2;
    const double Mo0 = rcap ? Mc0 : Md0;
    const double Mo1 = rcap ? Mc1 : Md1;
    const double Mo2 = rcap ? Mc2 : Md2;

    // Force on i and the torques (detail::assemble).
    const double nf0 = n1 * Ft2 - n2 * Ft1, nf1 = n2 * Ft0 - n0 * Ft2, nf2 = n0 * Ft1 - n1 * Ft0;
    const double fnc = Fn + Fcoh;
    b.fx[l] = fnc * n0 + Ft0;
    b.fy[l] = fnc * n1 + Ft1;
    b.fz[l] = fnc * n2 + Ft2;
    b.tix[l] = -ci * nf0 - Mo0;
    b.tiy[l] = -ci * nf1 - Mo1;
    b.tiz[l] = -ci * nf2 - Mo2;
    b.tjx[l] = -cj * nf0 + Mo0;
    b.tjy[l] = -cj * nf1 + Mo1;
    b.tjz[l] = -cj * nf2 + Mo2;
    b.normal_force[l] = Fn;
    b.overlap[l] = delta;
    b.touch[l] = touch;
    if constexpr (kUpdate) {  // written on every lane: a conditional store would keep AVX2 builds scalar
      b.xi0[l] = x0;
      b.xi1[l] = x1;
      b.xi2[l] = x2;
      b.mh0[l] = rcap ? Mo0 : M0;
      b.mh1[l] = rcap ? Mo1 : M1;
      b.mh2[l] = rcap ? Mo2 : M2;
    }
  }
}

}  // namespace sid
