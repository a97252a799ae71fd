#pragma once
// Helpers shared by the V6-V10 physics validation tests (PHYSICS.md section 4): id lookup in the re-sorted
// store, Hertz closed forms, a least-squares slope, and the single-sphere-on-a-floor scene of the LIGGGHTS
// decks.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/material_table.h"
#include "engine/simulation.h"

namespace sid::test {

// Exact Hertz contact-time constant 2 * int_0^1 dx / sqrt(1 - x^{5/2}).
inline constexpr double kHertzTimeConstant = 2.9432752;

// The store is re-sorted at every neighbor rebuild: always look particles up by id.
inline std::size_t index_of(const ParticleStore& s, std::int64_t id) {
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (s.id[i] == id) return i;
  throw std::out_of_range("particle id not found");
}

inline double sphere_mass(double R, double rho) {
  return 4.0 / 3.0 * M_PI * R * R * R * rho;
}

// Same-material sphere-wall Hertz contact time at normal speed v (m* = m, R* = R, E* = E/(2(1-nu^2))),
// computed the way the decks' obl.py does to pick dt = tau/2000.
inline double wall_contact_time(const Species& sp, double R, double v) {
  const double m = sphere_mass(R, sp.density);
  const double Es = sp.youngs_modulus / (2.0 * (1.0 - sp.poisson_ratio * sp.poisson_ratio));
  const double k = 4.0 / 3.0 * Es * std::sqrt(R);
  const double dmax = std::pow(5.0 * m * v * v / (4.0 * k), 0.4);
  return kHertzTimeConstant * dmax / v;
}

// Least-squares slope of y(t).
inline double fit_slope(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sy += y[i];
    stt += t[i] * t[i];
    sty += t[i] * y[i];
  }
  return (n * sty - st * sy) / (n * stt - st * st);
}

// Bisection root of f(d) = target on [0, hi] for an increasing f (static overlaps).
template <class F>
inline double solve_increasing(F f, double target, double hi) {
  double lo = 0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > target ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// A box with one floor wall (zlo at z = 0) and no gravity unless set; skin as given.
inline SimulationSettings floor_box(double half_width, double height, double dt, double skin) {
  SimulationSettings s;
  s.domain.lo = Vec3(-half_width, -half_width, 0.0);
  s.domain.hi = Vec3(half_width, half_width, height);
  s.domain.periodic = {false, false, false};
  s.walls = {"zlo"};
  s.gravity = Vec3::Zero();
  s.dt = dt;
  s.skin = skin;
  s.lost = LostPolicy::kError;
  return s;
}

}  // namespace sid::test
