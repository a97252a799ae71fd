#pragma once
// The contact law of LIGGGHTS 3.8 `gran model hertz tangential history cohesion sjkr rolling_friction epsd`
// as pure functions (../shared/PHYSICS.md section 2). No state beyond the per-contact history passed in.
#include <cmath>

#include "core/material_table.h"
#include "core/vec3.h"

namespace sid {

// Per-contact memory: tangential spring displacement xi and rolling spring torque M_h, global frame.
struct ContactHistory {
  Vec3 xi = Vec3::Zero();
  Vec3 Mh = Vec3::Zero();
  void clear() {
    xi.setZero();
    Mh.setZero();
  }
  bool empty() const { return xi.isZero(0) && Mh.isZero(0); }
};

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
inline double hertz_stiffness(double E_eff, double R_eff) { return 4.0 / 3.0 * E_eff * std::sqrt(R_eff); }
inline double hertz_normal_force(double E_eff, double R_eff, double delta) {
  return hertz_stiffness(E_eff, R_eff) * delta * std::sqrt(delta);
}
// Lens-intersection circle area of two spheres at centre distance r (SJKR contact area).
inline double sjkr_area_pair(double r, double Ri, double Rj) {
  return -M_PI / 4.0 * ((r - Ri - Rj) * (r + Ri - Rj) * (r - Ri + Rj) * (r + Ri + Rj)) / (r * r);
}
// Circle where a sphere of radius R at overlap delta cuts a plane: pi (2 R delta - delta^2).
inline double sjkr_area_wall(double R, double delta) { return M_PI * (2.0 * R * delta - delta * delta); }
inline double rolling_stiffness(double kn, double mu_r, double R_r) { return 2.25 * kn * mu_r * mu_r * R_r * R_r; }
// m* with LIGGGHTS' frozen rule: a frozen partner has infinite mass (j tested last).
inline double effective_mass(double mi, double mj, bool frozen_i, bool frozen_j) {
  double m = mi * mj / (mi + mj);
  if (frozen_i) m = mj;
  if (frozen_j) m = mi;
  return m;
}

namespace detail {
// Tangential history (2.4) and EPSD rolling (2.5) shared by pair and wall contacts.
// Returns Ft (force on i) and M (rolling torque: i gets -M, j gets +M); updates h.
inline void tangential_rolling(const Vec3& n, double Fn, double kt, double gt, double kn, double R_eff,
                               double I_r, const Vec3& vtr, Vec3 dw, bool torsion, const PairConstants& pc,
                               double dt, bool update, ContactHistory& h, Vec3& Ft, Vec3& M) {
  const double absFn = std::fabs(Fn);
  // xi += v_tr dt, then projected onto the tangent plane (never rescaled, as LIGGGHTS does).
  // LIGGGHTS' setup force pass (update = false) leaves xi untouched.
  if (update) {
    h.xi += vtr * dt;
    h.xi -= h.xi.dot(n) * n;
  }
  Ft = -kt * h.xi;
  const double shear = kt * h.xi.norm();
  const double cap = pc.friction * absFn;
  if (shear > cap) {
    if (shear != 0.0) {
      Ft *= cap / shear;
      if (update) h.xi = -Ft / kt;  // store the slid spring; no dashpot while sliding
    } else {
      Ft.setZero();
    }
  } else {
    Ft -= gt * vtr;  // dashpot under the cap, uncapped
  }
  if (!torsion) dw -= dw.dot(n) * n;
  const double kr = rolling_stiffness(kn, pc.rolling_friction, R_eff);
  M = h.Mh + (kr * dt) * dw;
  const double mag = M.norm();
  const double mmax = absFn * R_eff * pc.rolling_friction;
  if (mag > mmax) {
    M *= mmax / mag;
    h.Mh = M;  // full mobilisation: no damping
  } else {
    h.Mh = M;
    M += (pc.rolling_damping * 2.0 * std::sqrt(I_r * kr)) * dw;
  }
}
}  // namespace detail

// Particle-particle contact. n points from j to i. Returns false when not touching and leaves h alone:
// how long a history outlives its contact is the caller's policy (pairs: while in the neighbor list).
inline bool pair_contact(const ContactBody& bi, const ContactBody& bj, const PairConstants& pc, bool torsion,
                         double dt, ContactHistory& h, ContactOutput& out, bool update = true) {
  const Vec3 d = bi.x - bj.x;
  const double r2 = d.squaredNorm();
  const double Rs = bi.radius + bj.radius;
  if (r2 >= Rs * Rs) return false;
  const double r = std::sqrt(r2);
  const Vec3 n = d / r;
  const double delta = Rs - r;
  const double ci = bi.radius - 0.5 * delta, cj = bj.radius - 0.5 * delta;
  const double R_eff = bi.radius * bj.radius / Rs;
  const double m_eff = effective_mass(bi.mass, bj.mass, bi.frozen, bj.frozen);
  const Vec3 vrel = bi.v - bj.v;
  const double vn = vrel.dot(n);
  const Vec3 vtr = vrel - vn * n + n.cross(ci * bi.w + cj * bj.w);

  const double sq = std::sqrt(R_eff * delta);
  const double Sn = 2.0 * pc.E_eff * sq, St = 8.0 * pc.G_eff * sq;
  const double kn = 4.0 / 3.0 * pc.E_eff * sq;
  const double gn = pc.damping_factor * std::sqrt(Sn * m_eff);
  const double gt = pc.damping_factor * std::sqrt(St * m_eff);
  const double Fn = kn * delta - gn * vn;  // unclamped: may be attractive at the end of a damped contact
  const double Fcoh = pc.cohesion != 0.0 ? -pc.cohesion * sjkr_area_pair(r, bi.radius, bj.radius) : 0.0;

  const double Ii = bi.mass * bi.radius * bi.radius, Ij = bj.mass * bj.radius * bj.radius;
  const double I_r = 1.4 * Ii * Ij / (Ii + Ij);
  Vec3 Ft, M;
  detail::tangential_rolling(n, Fn, St, gt, kn, R_eff, I_r, vtr, bi.w - bj.w, torsion, pc, dt, update, h, Ft, M);

  const Vec3 nxFt = n.cross(Ft);
  out.force_i = (Fn + Fcoh) * n + Ft;
  out.torque_i = -ci * nxFt - M;
  out.torque_j = -cj * nxFt + M;
  out.normal_force = Fn;
  out.overlap = delta;
  return true;
}

// A plane wall of material pc (grain-wall constants), normal `nw` pointing into the domain, through point p.
// Twisting is never resisted at walls (the authors' walls omit torsionTorque).
inline bool wall_contact(const ContactBody& b, const Vec3& p, const Vec3& nw, const Vec3& v_wall,
                         const PairConstants& pc, double dt, ContactHistory& h, ContactOutput& out,
                         bool update = true) {
  const double dist = (b.x - p).dot(nw);
  if (dist >= b.radius) {
    h.clear();
    return false;
  }
  const double delta = b.radius - dist;
  const double ci = b.radius - 0.5 * delta;
  const double R_eff = b.radius;
  const Vec3 vrel = b.v - v_wall;
  const double vn = vrel.dot(nw);
  const Vec3 vtr = vrel - vn * nw + nw.cross(ci * b.w);
  const double sq = std::sqrt(R_eff * delta);
  const double Sn = 2.0 * pc.E_eff * sq, St = 8.0 * pc.G_eff * sq;
  const double kn = 4.0 / 3.0 * pc.E_eff * sq;
  const double gn = pc.damping_factor * std::sqrt(Sn * b.mass);
  const double gt = pc.damping_factor * std::sqrt(St * b.mass);
  const double Fn = kn * delta - gn * vn;
  const double Fcoh = pc.cohesion != 0.0 ? -pc.cohesion * sjkr_area_wall(b.radius, delta) : 0.0;
  const double I_r = 1.4 * b.mass * b.radius * b.radius;
  // LIGGGHTS' surface model hands the rolling model w * c_i / (R - delta) for walls.
  const Vec3 dw = (dist > 0.0 ? ci / dist : 1.0) * b.w;  // guard: centre behind the plane
  Vec3 Ft, M;
  detail::tangential_rolling(nw, Fn, St, gt, kn, R_eff, I_r, vtr, dw, false, pc, dt, update, h, Ft, M);
  out.force_i = (Fn + Fcoh) * nw + Ft;
  out.torque_i = -ci * nw.cross(Ft) - M;
  out.torque_j.setZero();
  out.normal_force = Fn;
  out.overlap = delta;
  return true;
}

}  // namespace sid
