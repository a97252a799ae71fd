#include "app/initial_conditions.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "sensors/diagnostics.h"

namespace sid {

namespace {

bool selected(const SetOp& op, std::int64_t id, const Vec3& x) {
  if (op.ids && std::find(op.ids->begin(), op.ids->end(), id) == op.ids->end()) return false;
  if (op.region) {
    const auto& b = *op.region;
    for (int a = 0; a < 3; ++a)
      if (x[a] < b[2 * a] || x[a] > b[2 * a + 1]) return false;
  }
  return true;
}

}  // namespace

void apply_sets(const RunConfig& cfg, Simulation& sim, Communicator& comm) {
  ParticleStore& s = sim.store();
  int set_number = 0;
  for (const SetOp& op : cfg.sets) {
    ++set_number;
    std::int64_t hits = 0;
    for (std::size_t i = 0; i < s.n_owned(); ++i) {
      if (!selected(op, s.id[i], s.x[i])) continue;
      ++hits;
      if (op.velocity) s.v[i] = *op.velocity;
      if (op.omega) s.w[i] = *op.omega;
      if (op.frozen) s.flags[i] = *op.frozen ? (s.flags[i] | kFrozen) : (s.flags[i] & ~kFrozen);
    }
    // A selection that matches nothing is almost always a unit or region mistake: say so.
    if (comm.sum_all(hits) == 0 && comm.rank() == 0)
      std::cerr << "sid: warning: " << cfg.path << ": [[set]] number " << set_number
                << " selects no particle (check its ids or region, in metres)\n";
  }
}

std::string check_start_timestep(RunConfig& cfg, const Simulation& sim, Communicator& comm, double r_min) {
  double speed = cfg.impact_speed;
  if (speed <= 0) {
    const double vmax = comm.max_all(max_speed(sim.store()));
    speed = std::max(vmax, std::sqrt(2.0 * cfg.sim.gravity.norm() * cfg.sim.domain.length(2)));
    if (speed <= 0) speed = 1.0;
    cfg.impact_speed = speed;
  }
  return check_timestep(cfg, sim.materials(), r_min, speed);
}

void check_start_overlaps(const RunConfig& cfg, const Simulation& sim, Communicator& comm) {
  // From positions alone (a force pass on copies of the store held three of them at once at 589k grains).
  const WorstOverlap w =
      worst_pair_overlap(sim.store(), sim.neighbors(), sim.mover_contacts(), cfg.sim.domain);
  const double worst = w.ratio;
  const std::int64_t ids[2] = {w.id_lo, w.id_hi};
  const double global = comm.max_all(worst);
  if (!(global > cfg.max_start_overlap)) return;
  // The rank holding the worst pair names it (ties: the lowest ids win, the same on every rank count).
  std::int64_t pair[2] = {worst == global ? std::min(ids[0], ids[1]) : INT64_MAX,
                          worst == global ? std::max(ids[0], ids[1]) : INT64_MAX};
  pair[0] = -comm.max_all(static_cast<double>(-pair[0]));
  pair[1] = -comm.max_all(static_cast<double>(-pair[1]));
  char msg[400];
  std::snprintf(
      msg, sizeof msg,
      "grains %lld and %lld start overlapping by %.3g of the smaller radius (limit [run] "
      "max_start_overlap = %g): overlapping grains fly apart at the first step; place them apart, or "
      "raise max_start_overlap if this is meant",
      static_cast<long long>(pair[0]), static_cast<long long>(pair[1]), global, cfg.max_start_overlap);
  throw ConfigError(msg);
}

}  // namespace sid
