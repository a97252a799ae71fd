#pragma once
// Single-contact impact experiments (PHYSICS.md V2-V5): a head-on pair or a sphere onto a plane wall, run
// through the full Simulation, with the contact time, peak force, peak overlap, COR and energy drift measured
// the way the LIGGGHTS check decks do (physics/liggghts_checks/binary_ana.py).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/material_table.h"
#include "engine/simulation.h"
#include "sensors/diagnostics.h"

// Own namespace: tests/support/probe_v6_v10.h defines similar helpers in sid::test.
namespace sid::test::collision {

// The exact Hertz contact-time constant 2 * int_0^1 dx / sqrt(1 - x^{5/2}).
inline constexpr double kHertzTimeConstant = 2.9432752;

// Store index of the owned particle with global id `id` (the store is re-sorted at every rebuild).
inline std::size_t index_of(const ParticleStore& s, std::int64_t id) {
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (s.id[i] == id) return i;
  throw std::out_of_range("no owned particle with id " + std::to_string(id));
}

// Elastic Hertz impact at approach speed v of a body of effective mass m_eff (PHYSICS.md V2).
struct HertzImpact {
  double delta_max, force_max, duration;
};
inline HertzImpact hertz_impact(double E_eff, double R_eff, double m_eff, double v) {
  HertzImpact h;
  h.delta_max = std::pow(15.0 * m_eff * v * v / (16.0 * E_eff * std::sqrt(R_eff)), 0.4);
  h.force_max = 4.0 / 3.0 * E_eff * std::sqrt(R_eff) * std::pow(h.delta_max, 1.5);
  h.duration = kHertzTimeConstant * h.delta_max / v;
  return h;
}

struct ImpactResult {
  double duration = std::numeric_limits<double>::quiet_NaN();  // contact time, interpolated start and end
  double force_max = 0;  // max |F| on the (first) particle over sampled steps
  double delta_max = 0;  // max sampled overlap
  double cor = std::numeric_limits<double>::quiet_NaN();  // -(v_n after) / (v_n before)
  double energy_drift = 0;  // max |E(t) - E(0)| / E(0) over every step (kinetic + rotational + elastic)
  std::uint64_t steps = 0;
  bool ended = false;
};

namespace detail {
// Follows the overlap step by step; the contact starts and ends where the linear interpolation of delta
// between two consecutive steps crosses zero.
struct OverlapTracker {
  double t_prev = 0, d_prev = -1, t_start = std::numeric_limits<double>::quiet_NaN();
  bool started = false, ended = false;
  double t_end = std::numeric_limits<double>::quiet_NaN();
  void sample(double t, double d) {
    if (!started && d > 0) {
      started = true;
      t_start = t_prev + (0 - d_prev) / (d - d_prev) * (t - t_prev);
    } else if (started && !ended && d <= 0) {
      ended = true;
      t_end = t_prev + (0 - d_prev) / (d - d_prev) * (t - t_prev);
    }
    t_prev = t;
    d_prev = d;
  }
};

// Runs `sim` until the tracked contact has ended (plus two force-free steps so the velocities are final).
template <class Overlap, class Force>
ImpactResult run_impact(Simulation& sim, Overlap overlap, Force force, double est_duration,
                        bool track_energy) {
  sim.setup();
  ImpactResult r;
  OverlapTracker tr;
  tr.d_prev = overlap(sim);
  const double e0 = track_energy ? energy_report(sim).total() : 0.0;
  // Generous cap so a contact that never ends (sticking) fails instead of looping forever.
  const double t_cap = sim.counters().time + 20.0 * est_duration + 1e3 * sim.settings().dt;
  int after = 0;
  while (after < 2) {
    sim.step();
    ++r.steps;
    const double t = sim.counters().time, d = overlap(sim);
    tr.sample(t, d);
    if (d > 0) {
      r.delta_max = std::max(r.delta_max, d);
      r.force_max = std::max(r.force_max, force(sim));
    }
    if (track_energy)
      r.energy_drift = std::max(r.energy_drift, std::fabs(energy_report(sim).total() - e0) / e0);
    if (tr.ended) ++after;
    if (t > t_cap) break;
  }
  r.ended = tr.ended;
  if (tr.ended) r.duration = tr.t_end - tr.t_start;
  return r;
}
}  // namespace detail

// Two spheres of species 0 on the x axis, surfaces `gap` apart, approaching head-on at relative speed v_rel
// (each at v_rel/2), as in.binary does.
inline ImpactResult pair_impact(const MaterialTable& mt, double v_rel, double dt, double gap,
                                bool track_energy = false) {
  const Species& sp = mt.species(0);
  const double R = sp.radius;
  SimulationSettings s;
  const double half = 20.0 * R;
  s.domain.lo = Vec3(-half, -half, -half);
  s.domain.hi = Vec3(half, half, half);
  s.domain.periodic = {false, false, false};
  s.walls = {};
  s.gravity = Vec3::Zero();
  s.dt = dt;
  s.skin = 0.5 * R;
  s.lost = LostPolicy::kError;
  Simulation sim(s, mt);
  sim.add_particle(1, 0, R, sp.density, Vec3(-R - 0.5 * gap, 0, 0), Vec3(0.5 * v_rel, 0, 0));
  sim.add_particle(2, 0, R, sp.density, Vec3(R + 0.5 * gap, 0, 0), Vec3(-0.5 * v_rel, 0, 0));
  auto overlap = [R](const Simulation& q) {
    const ParticleStore& st = q.store();
    return 2 * R - (st.x[index_of(st, 2)] - st.x[index_of(st, 1)]).norm();
  };
  auto force = [](const Simulation& q) { return q.store().f[index_of(q.store(), 1)].norm(); };
  const double m = sim.store().mass[0];
  const double est = hertz_impact(mt.pair(0, 0).E_eff, R / 2, m / 2, v_rel).duration + gap / v_rel;
  ImpactResult r = detail::run_impact(sim, overlap, force, est, track_energy);
  const ParticleStore& st = sim.store();
  // Normal n = (x_1 - x_2)/r = -x: the relative normal velocity is v_rel before, -COR * v_rel after.
  r.cor = (st.v[index_of(st, 2)].x() - st.v[index_of(st, 1)].x()) / v_rel;
  return r;
}

// A sphere of species 0 falling at speed v onto a `zlo` plane made of species `wall_species`, `gap` above it.
inline ImpactResult wall_impact(const MaterialTable& mt, int wall_species, double v, double dt, double gap,
                                bool track_energy = false) {
  const Species& sp = mt.species(0);
  const double R = sp.radius;
  SimulationSettings s;
  s.domain.lo = Vec3(-5 * R, -5 * R, 0);
  s.domain.hi = Vec3(5 * R, 5 * R, 10 * R);
  s.domain.periodic = {false, false, false};
  s.walls = {"zlo"};
  s.wall_species = wall_species;
  s.gravity = Vec3::Zero();
  s.dt = dt;
  s.skin = 0.5 * R;
  s.lost = LostPolicy::kError;
  Simulation sim(s, mt);
  sim.add_particle(1, 0, R, sp.density, Vec3(0, 0, R + gap), Vec3(0, 0, -v));
  auto overlap = [R](const Simulation& q) { return R - q.store().x[0].z(); };
  auto force = [](const Simulation& q) { return q.store().f[0].norm(); };
  const double m = sim.store().mass[0];
  const double est = hertz_impact(mt.pair(0, wall_species).E_eff, R, m, v).duration + gap / v;
  ImpactResult r = detail::run_impact(sim, overlap, force, est, track_energy);
  r.cor = sim.store().v[0].z() / v;
  return r;
}

}  // namespace sid::test::collision
