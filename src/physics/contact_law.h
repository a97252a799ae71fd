#pragma once
// The contact law of LIGGGHTS 3.8 `gran model hertz tangential history cohesion sjkr rolling_friction epsd`
// as pure functions (../shared/PHYSICS.md section 2). No state beyond the per-contact history passed in.
#include <cmath>

#include "core/contact_history.h"
#include "core/material_table.h"
#include "core/vec3.h"

// The kernels are called per contact per step: force them inline into the force loops.
#define SID_HOT_INLINE inline __attribute__((always_inline))

namespace sid {

// Kinematic state of one body in a contact.
struct ContactBody {
  Vec3 x, v, w;
  double radius = 0, mass = 0;
  bool frozen = false;
};

// Result of one contact evaluation: force on i (j gets -force_i), torques on i and j.
struct ContactOutput {
  Vec3 force_i = Vec3::Zero();
  Vec3 torque_i = Vec3::Zero();
  Vec3 torque_j = Vec3::Zero();
  double normal_force = 0;  // F_n of the normal model (spring + damping, no cohesion), signed
  double overlap = 0;       // delta > 0
};

// ---- small closed-form pieces (unit-tested against PHYSICS.md V1) ----
inline double hertz_stiffness(double E_eff, double R_eff) {
  return 4.0 / 3.0 * E_eff * std::sqrt(R_eff);
}
inline double hertz_normal_force(double E_eff, double R_eff, double delta) {
  return hertz_stiffness(E_eff, R_eff) * delta * std::sqrt(delta);
}
// Lens-intersection circle area of two spheres at centre distance r (SJKR contact area).
inline double sjkr_area_pair(double r, double Ri, double Rj) {
  return -M_PI / 4.0 * ((r - Ri - Rj) * (r + Ri - Rj) * (r - Ri + Rj) * (r + Ri + Rj)) / (r * r);
}
// Circle where a sphere of radius R at overlap delta cuts a plane: pi (2 R delta - delta^2).
inline double sjkr_area_wall(double R, double delta) {
  return M_PI * (2.0 * R * delta - delta * delta);
}
inline double rolling_stiffness(double kn, double mu_r, double R_r) {
  return 2.25 * kn * mu_r * mu_r * R_r * R_r;
}
// m* with LIGGGHTS' frozen rule: a frozen partner has infinite mass (j tested last).
inline double effective_mass(double mi, double mj, bool frozen_i, bool frozen_j) {
  double m = mi * mj / (mi + mj);
  if (frozen_i) m = mj;
  if (frozen_j) m = mi;
  return m;
}

namespace detail {
// Scalar 3-vector helpers: the kernels run once per contact per step, and plain scalar code compiles to
// about half the instructions of Eigen's 2+1-lane packets for 3-vectors.
SID_HOT_INLINE double dot3(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
SID_HOT_INLINE void cross3(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// Tangential history (2.4) and EPSD rolling (2.5) shared by pair and wall contacts.
// Computes Ft (force on i) and M (rolling torque: i gets -M, j gets +M); updates the history xi, Mh.
SID_HOT_INLINE void tangential_rolling(const double* n, double Fn, double kt, double gt, double kn,
                                       double R_eff, double I_r, const double* vtr, double* dw, bool torsion,
                                       const PairConstants& pc, double dt, bool update, double* xi,
                                       double* Mh, double* Ft, double* M) {
  const double absFn = std::fabs(Fn);
  // xi += v_tr dt, then projected onto the tangent plane (never rescaled, as LIGGGHTS does).
  // LIGGGHTS' setup force pass (update = false) leaves xi untouched.
  if (update) {
    for (int k = 0; k < 3; ++k) xi[k] += vtr[k] * dt;
    const double rsht = dot3(xi, n);
    for (int k = 0; k < 3; ++k) xi[k] -= rsht * n[k];
  }
  for (int k = 0; k < 3; ++k) Ft[k] = -kt * xi[k];
  const double cap = pc.friction * absFn;
  // |kt xi| > cap compared in squares: the square root is only needed on the (rare) sliding branch.
  const double shear2 = kt * kt * dot3(xi, xi);
  if (shear2 > cap * cap) {
    const double shear = std::sqrt(shear2);
    if (shear != 0.0) {
      const double ratio = cap / shear;
      for (int k = 0; k < 3; ++k) Ft[k] *= ratio;
      if (update)
        for (int k = 0; k < 3; ++k) xi[k] = -Ft[k] / kt;  // store the slid spring; no dashpot while sliding
    } else {
      Ft[0] = Ft[1] = Ft[2] = 0.0;
    }
  } else {
    for (int k = 0; k < 3; ++k) Ft[k] -= gt * vtr[k];  // dashpot under the cap, uncapped
  }
  if (!torsion) {
    const double wn = dot3(dw, n);
    for (int k = 0; k < 3; ++k) dw[k] -= wn * n[k];
  }
  const double kr = rolling_stiffness(kn, pc.rolling_friction, R_eff);
  for (int k = 0; k < 3; ++k) M[k] = Mh[k] + (kr * dt) * dw[k];
  const double mag2 = dot3(M, M);
  const double mmax = absFn * R_eff * pc.rolling_friction;
  // The setup pass (update = false) computes the torque but stores nothing, as LIGGGHTS' does (verified
  // step by step against liggghts 3.8.0 on a spinning sphere resting on a wall).
  if (mag2 > mmax * mmax) {
    const double factor = mmax / std::sqrt(mag2);
    for (int k = 0; k < 3; ++k) M[k] *= factor;  // full mobilisation: no damping
    if (update)
      for (int k = 0; k < 3; ++k) Mh[k] = M[k];
  } else {
    const double cr = pc.rolling_damping * 2.0 * std::sqrt(I_r * kr);
    for (int k = 0; k < 3; ++k) {
      if (update) Mh[k] = M[k];
      M[k] += cr * dw[k];
    }
  }
}

// R*, the harmonic mean mass and the rolling inertia share one division (they are all harmonic means).
struct HarmonicMeans {
  double R_eff, m_harm, I_r;
};
SID_HOT_INLINE HarmonicMeans harmonic_means(double Ri, double Rj, double mi, double mj, double Rs) {
  const double Ii = mi * Ri * Ri, Ij = mj * Rj * Rj;
  const double ms = mi + mj, Is = Ii + Ij;
  const double inv = 1.0 / (Rs * ms * Is);
  return {Ri * Rj * (ms * Is) * inv, mi * mj * (Rs * Is) * inv, 1.4 * Ii * Ij * (Rs * ms) * inv};
}

// Hertz normal model (2.2): secant stiffness, Mindlin tangential stiffness and damping, signed F_n.
struct HertzNormal {
  double kn, kt, gt, Fn;
};
SID_HOT_INLINE HertzNormal hertz_normal(const PairConstants& pc, double R_eff, double m_eff, double delta,
                                        double vn) {
  const double sq = std::sqrt(R_eff * delta);
  const double Sn = 2.0 * pc.E_eff * sq;
  const double kn = 4.0 / 3.0 * pc.E_eff * sq;
  const double gn = pc.damping_factor * std::sqrt(Sn * m_eff);
  // gamma_t = damping_factor sqrt(S_t m*) = gamma_n sqrt(4 G*/E*): one square root less.
  const double gt = gn * pc.shear_damping_ratio;
  // Unclamped: may be attractive at the end of a damped contact (LIGGGHTS limitForce off).
  return {kn, 8.0 * pc.G_eff * sq, gt, kn * delta - gn * vn};
}

// Tangential and rolling models, then the force on i and the torques (j's torque only for pairs).
SID_HOT_INLINE void assemble(const double* n, const HertzNormal& hn, double Fcoh, double delta, double R_eff,
                             double I_r, double ci, double cj, const double* vtr, double* dw, bool torsion,
                             const PairConstants& pc, double dt, bool update, ContactHistory& h,
                             ContactOutput& out) {
  double Ft[3], M[3];
  tangential_rolling(n, hn.Fn, hn.kt, hn.gt, hn.kn, R_eff, I_r, vtr, dw, torsion, pc, dt, update, h.xi.data(),
                     h.Mh.data(), Ft, M);
  double nxFt[3];
  cross3(n, Ft, nxFt);
  const double fnc = hn.Fn + Fcoh;
  for (int k = 0; k < 3; ++k) {
    out.force_i[k] = fnc * n[k] + Ft[k];
    out.torque_i[k] = -ci * nxFt[k] - M[k];
    out.torque_j[k] = -cj * nxFt[k] + M[k];
  }
  out.normal_force = hn.Fn;
  out.overlap = delta;
}
}  // namespace detail

// Particle-particle contact on raw state (the force loops call this). n points from j to i. Returns false
// when not touching and leaves h alone: how long a history outlives its contact is the caller's policy
// (pairs: while in the neighbor list).
SID_HOT_INLINE bool pair_contact_state(const Vec3& xi, const Vec3& vi, const Vec3& wi, double Ri, double mi,
                                       bool fi, const Vec3& xj, const Vec3& vj, const Vec3& wj, double Rj,
                                       double mj, bool fj, const PairConstants& pc, bool torsion, double dt,
                                       ContactHistory& h, ContactOutput& out, bool update = true) {
  const double d[3] = {xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]};
  const double r2 = detail::dot3(d, d);
  const double Rs = Ri + Rj;
  if (r2 >= Rs * Rs) return false;
  const double r = std::sqrt(r2);
  const double rinv = 1.0 / r;
  const double n[3] = {d[0] * rinv, d[1] * rinv, d[2] * rinv};
  const double delta = Rs - r;
  const double ci = Ri - 0.5 * delta, cj = Rj - 0.5 * delta;
  const detail::HarmonicMeans hm = detail::harmonic_means(Ri, Rj, mi, mj, Rs);
  const double R_eff = hm.R_eff, I_r = hm.I_r;
  const double m_eff = fi ? mj : (fj ? mi : hm.m_harm);  // frozen partner: infinite mass
  const double vrel[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
  const double vn = detail::dot3(vrel, n);
  const double wsum[3] = {ci * wi[0] + cj * wj[0], ci * wi[1] + cj * wj[1], ci * wi[2] + cj * wj[2]};
  double nxw[3];
  detail::cross3(n, wsum, nxw);
  const double vtr[3] = {vrel[0] - vn * n[0] + nxw[0], vrel[1] - vn * n[1] + nxw[1],
                         vrel[2] - vn * n[2] + nxw[2]};

  const detail::HertzNormal hn = detail::hertz_normal(pc, R_eff, m_eff, delta, vn);
  // SJKR lens area -(pi/4)(r-Ri-Rj)(r+Ri-Rj)(r-Ri+Rj)(r+Ri+Rj)/r^2, with 1/r^2 from rinv.
  const double Fcoh =
      pc.cohesion != 0.0
          ? pc.cohesion * (M_PI / 4.0) * ((r - Rs) * (r + Ri - Rj) * (r - Ri + Rj) * (r + Rs)) * (rinv * rinv)
          : 0.0;
  double dw[3] = {wi[0] - wj[0], wi[1] - wj[1], wi[2] - wj[2]};
  detail::assemble(n, hn, Fcoh, delta, R_eff, I_r, ci, cj, vtr, dw, torsion, pc, dt, update, h, out);
  return true;
}

// Particle-particle contact of two bodies (same law as pair_contact_state).
inline bool pair_contact(const ContactBody& bi, const ContactBody& bj, const PairConstants& pc, bool torsion,
                         double dt, ContactHistory& h, ContactOutput& out, bool update = true) {
  return pair_contact_state(bi.x, bi.v, bi.w, bi.radius, bi.mass, bi.frozen, bj.x, bj.v, bj.w, bj.radius,
                            bj.mass, bj.frozen, pc, torsion, dt, h, out, update);
}

// A plane wall of material pc (grain-wall constants), normal `nw` pointing into the domain, through point p.
// Twisting is never resisted at walls (the authors' walls omit torsionTorque). Clears h when not touching
// (LIGGGHTS' wall model does).
SID_HOT_INLINE bool wall_contact_state(const Vec3& x, const Vec3& v, const Vec3& w, double R, double m,
                                       const Vec3& p, const Vec3& nw, const Vec3& v_wall,
                                       const PairConstants& pc, double dt, ContactHistory& h,
                                       ContactOutput& out, bool update = true) {
  const double dist = (x[0] - p[0]) * nw[0] + (x[1] - p[1]) * nw[1] + (x[2] - p[2]) * nw[2];
  if (dist >= R) {
    h.clear();
    return false;
  }
  const double n[3] = {nw[0], nw[1], nw[2]};
  const double delta = R - dist;
  const double ci = R - 0.5 * delta;
  const double R_eff = R;
  const double vrel[3] = {v[0] - v_wall[0], v[1] - v_wall[1], v[2] - v_wall[2]};
  const double vn = detail::dot3(vrel, n);
  const double cw[3] = {ci * w[0], ci * w[1], ci * w[2]};
  double nxw[3];
  detail::cross3(n, cw, nxw);
  const double vtr[3] = {vrel[0] - vn * n[0] + nxw[0], vrel[1] - vn * n[1] + nxw[1],
                         vrel[2] - vn * n[2] + nxw[2]};
  const detail::HertzNormal hn = detail::hertz_normal(pc, R_eff, m, delta, vn);
  const double Fcoh = pc.cohesion != 0.0 ? -pc.cohesion * sjkr_area_wall(R, delta) : 0.0;
  const double I_r = 1.4 * m * R * R;
  // LIGGGHTS' surface model hands the rolling model w * c_i / (R - delta) for walls.
  const double lever = dist > 0.0 ? ci / dist : 1.0;  // guard: centre behind the plane
  double dw[3] = {lever * w[0], lever * w[1], lever * w[2]};
  detail::assemble(n, hn, Fcoh, delta, R_eff, I_r, ci, 0.0, vtr, dw, false, pc, dt, update, h, out);
  out.torque_j = Vec3::Zero();
  return true;
}

inline bool wall_contact(const ContactBody& b, const Vec3& p, const Vec3& nw, const Vec3& v_wall,
                         const PairConstants& pc, double dt, ContactHistory& h, ContactOutput& out,
                         bool update = true) {
  return wall_contact_state(b.x, b.v, b.w, b.radius, b.mass, p, nw, v_wall, pc, dt, h, out, update);
}

}  // namespace sid
