#include "engine/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

namespace sid {

namespace {
using Clock = std::chrono::steady_clock;
// Adds the time since `t` to phase p and restarts `t`.
inline void lap(PhaseTimers& tm, Phase p, Clock::time_point& t) {
  const Clock::time_point now = Clock::now();
  tm.seconds[static_cast<int>(p)] += std::chrono::duration<double>(now - t).count();
  t = now;
}
}  // namespace

const char* phase_name(Phase p) {
  static const char* names[] = {"kick_drift",  "neighbor",     "halo",        "before_force",
                                "pair_forces", "mover_forces", "wall_forces", "body_forces",
                                "observers",   "kick",         "after_step"};
  return names[static_cast<int>(p)];
}

double PhaseTimers::total() const {
  double t = 0;
  for (double s : seconds) t += s;
  return t;
}

std::string PhaseTimers::top(int n) const {
  std::array<int, static_cast<int>(Phase::kCount)> order{};
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return seconds[a] > seconds[b]; });
  const double all = total();
  std::ostringstream o;
  for (int k = 0; k < n && k < static_cast<int>(order.size()) && all > 0; ++k)
    o << (k ? ", " : "") << phase_name(static_cast<Phase>(order[k])) << " "
      << static_cast<int>(std::lround(100 * seconds[order[k]] / all)) << " %";
  return o.str();
}

Simulation::Simulation(SimulationSettings settings, MaterialTable materials)
    : settings_(std::move(settings)),
      materials_(std::move(materials)),
      serial_(std::make_unique<SerialExchange>(settings_.domain)),
      ex_(serial_.get()) {
  for (const auto& name : settings_.walls) {
    if (name.size() != 3 || name[0] < 'x' || name[0] > 'z' ||
        (name.substr(1) != "lo" && name.substr(1) != "hi"))
      throw std::invalid_argument("unknown wall '" + name + "' (use xlo, xhi, ylo, yhi, zlo, zhi)");
    if (settings_.domain.periodic[name[0] - 'x'])
      throw std::invalid_argument("wall '" + name + "' on a periodic axis");
    walls_.push_back(box_wall(name, settings_.domain, settings_.wall_species));
  }
  store_.set_wall_count(static_cast<int>(walls_.size()));
}

void Simulation::add_particle(std::int64_t id, int species, double radius, double density, const Vec3& x,
                              const Vec3& v, const Vec3& w, bool frozen) {
  save_histories_once();
  if (store_.n_ghost() != 0) store_.clear_ghosts();
  const double m = 4.0 / 3.0 * M_PI * radius * radius * radius * density;
  store_.add_owned(id, species, radius, m, x, v, w, frozen ? kFrozen : 0);
  ready_ = false;
}

void Simulation::save_histories_once() {
  if (histories_saved_ || nl_.row_start.empty()) return;
  nl_.save_histories(store_, materials_.interaction().history);
  histories_saved_ = true;
}

void Simulation::set_materials(MaterialTable mt) {
  if (mt.species_count() != materials_.species_count())
    throw std::invalid_argument("a material swap must keep the number of species");
  materials_ = std::move(mt);  // walls refer to a species index, so they follow the new table
  ready_ = false;
}

void Simulation::resume_materials(MaterialTable mt) {
  if (mt.species_count() != materials_.species_count())
    throw std::invalid_argument("a material swap must keep the number of species");
  materials_ = std::move(mt);
}

void Simulation::set_timestep(double dt) {
  if (!(dt > 0)) throw std::invalid_argument("time step must be positive");
  if (dt == settings_.dt) return;
  c_.dt_time0 = c_.time;
  c_.dt_step0 = c_.step;
  settings_.dt = dt;
}

void Simulation::zero_velocities() {
  for (std::size_t i = 0; i < store_.n_owned(); ++i)
    if (!store_.frozen(i)) {
      store_.v[i].setZero();
      store_.w[i].setZero();
    }
  ready_ = false;  // ghosts and the t = 0 force pass follow the new state
}

std::size_t Simulation::remove_above(double z) {
  save_histories_once();  // by id: the removal below invalidates the list's particle indices
  if (store_.n_ghost() != 0) store_.clear_ghosts();
  std::vector<std::size_t> gone;
  for (std::size_t i = 0; i < store_.n_owned(); ++i)
    if (store_.x[i][2] > z) gone.push_back(i);
  store_.remove_owned(gone);
  ready_ = false;
  return gone.size();
}

double Simulation::max_radius() const {
  double r = 0;
  for (std::size_t i = 0; i < store_.n_owned(); ++i) r = std::max(r, store_.radius[i]);
  return r;
}

void Simulation::classify_and_size() {
  for (std::size_t i = 0; i < store_.n_owned(); ++i) {
    std::uint8_t& fl = store_.flags[i];
    fl &= static_cast<std::uint8_t>(~kMover);
    if ((fl & kFrozen) && !store_.v[i].isZero(0)) fl |= kMover;
  }
  const double r_max = ex_->max_all(max_radius());
  range_ = 2.0 * r_max + settings_.skin;
  const Domain& d = settings_.domain;
  for (int a = 0; a < 3; ++a)
    if (d.periodic[a] && d.length(a) < 2.0 * range_) {
      std::ostringstream m;
      m << "periodic length along " << char('x' + a) << " (" << d.length(a)
        << " m) must be at least twice the pair cutoff + skin (" << 2 * range_ << " m)";
      throw std::invalid_argument(m.str());
    }
}

void Simulation::setup() {
  save_histories_once();  // the list still indexes the ghosts cleared next
  if (store_.n_ghost() != 0) store_.clear_ghosts();
  classify_and_size();
  rebuild();
  compute_forces(false);
  ready_ = true;
}

void Simulation::check_lost() {
  const Domain& d = settings_.domain;
  std::vector<std::size_t> gone;
  std::string error;
  for (std::size_t i = 0; i < store_.n_owned(); ++i) {
    // Non-finite state never heals and never leaves the box by itself: stop with the particle named.
    if (error.empty() && !(store_.x[i].allFinite() && store_.v[i].allFinite() && store_.w[i].allFinite() &&
                           store_.f[i].allFinite())) {
      std::ostringstream m;
      m.precision(9);
      const Vec3 &x = store_.x[i], &v = store_.v[i], &f = store_.f[i];
      m << "particle " << store_.id[i] << " has a non-finite state at step " << c_.step << ": x = (" << x[0]
        << ", " << x[1] << ", " << x[2] << ") m, v = (" << v[0] << ", " << v[1] << ", " << v[2]
        << ") m/s, last force = (" << f[0] << ", " << f[1] << ", " << f[2]
        << ") N (a NaN or infinite input, coincident grains, or an overlap the contact law cannot take;"
           " check the initial state and the time step)";
      error = m.str();
      continue;
    }
    bool out = false;
    for (int a = 0; a < 3 && !out; ++a) {
      if (d.periodic[a]) continue;
      const double p = store_.x[i][a];
      if (p < d.lo[a] || (p > d.hi[a] && !(a == 2 && settings_.open_top))) out = true;
    }
    if (!out) continue;
    if (store_.mover(i)) {
      ++c_.movers_removed;
    } else if (settings_.lost == LostPolicy::kDelete) {
      ++c_.lost;
    } else if (error.empty()) {
      std::ostringstream m;
      m.precision(9);
      const Vec3& x = store_.x[i];
      const Vec3& v = store_.v[i];
      m << "particle " << store_.id[i] << " left the domain at step " << c_.step << ": x = (" << x[0] << ", "
        << x[1] << ", " << x[2] << ") m, v = (" << v[0] << ", " << v[1] << ", " << v[2]
        << ") m/s (set [run] lost_particles = \"delete\" to remove such particles)";
      error = m.str();
    }
    gone.push_back(i);
  }
  // Every rank must stop together, also those that lost nothing.
  const bool any_error = ex_->any(!error.empty());
  if (any_error)
    throw LostParticleError(error.empty() ? std::string("a particle left the domain or became non-finite on "
                                                        "another rank")
                                          : error);
  store_.remove_owned(gone);
}

void Simulation::rebuild() {
  if (!histories_saved_) nl_.save_histories(store_, materials_.interaction().history);
  histories_saved_ = false;
  store_.clear_ghosts();
  const Domain& d = settings_.domain;
  // Wrap owned particles into the box along periodic axes: one period in a step (the usual case, one
  // addition), any number of periods for an input placed far outside.
  for (std::size_t i = 0; i < store_.n_owned(); ++i)
    for (int a = 0; a < 3; ++a) {
      if (!d.periodic[a]) continue;
      double& p = store_.x[i][a];
      const double L = d.length(a);
      if (p < d.lo[a])
        p += L;
      else if (p >= d.hi[a])
        p -= L;
      if ((p < d.lo[a] || p >= d.hi[a]) && std::isfinite(p)) {
        p -= L * std::floor((p - d.lo[a]) / L);
        if (p >= d.hi[a]) p = d.lo[a];  // (p - lo) / L rounded up to a whole number: p sits on the seam
      }
    }
  // Particles that crossed a slab face go to their new owner with every history that involves them.
  ex_->maybe_rebalance(store_, c_.step);
  ex_->migrate(store_, nl_.saved(), movers_.histories());
  check_lost();
  // Grid over the box plus one interaction range on every side; the top follows the highest particle.
  Vec3 lo = d.lo - Vec3::Constant(range_), hi = d.hi + Vec3::Constant(range_);
  for (std::size_t i = 0; i < store_.n_owned(); ++i) hi[2] = std::max(hi[2], store_.x[i][2] + range_);
  hi[2] = ex_->max_all(hi[2]);  // one global grid: the ordering keys must agree on every rank
  const CellGrid grid = CellGrid::covering(lo, hi, range_);
  // Owned particles in cell order for cache locality.
  {
    std::vector<std::int64_t> cell(store_.n_owned());
    for (std::size_t i = 0; i < cell.size(); ++i) cell[i] = grid.linear(grid.coords(store_.x[i]));
    std::vector<std::size_t> perm(cell.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) {
      return cell[a] != cell[b] ? cell[a] < cell[b] : store_.id[a] < store_.id[b];
    });
    store_.permute_owned(perm);
  }
  ex_->build_halo(store_, range_);
  images_.build(store_, d, range_);
  nl_.build(store_, d, grid, settings_.skin, materials_.interaction().history);
  movers_.index(store_);
  wall_cand_ = wall_candidates(store_, walls_, settings_.skin);
  max_drift2_ = 0;
  mover_left_box_ = false;
  for (std::size_t i = 0; i < store_.size(); ++i) store_.x_at_build[i] = store_.x[i];
  ++c_.rebuilds;
}

bool Simulation::needs_rebuild() const {
  const bool local = max_drift2_ > 0.25 * settings_.skin * settings_.skin || mover_left_box_;
  return ex_->any(local);  // a global decision: every rank rebuilds at the same step
}

void Simulation::compute_forces(bool update, bool record) {
  c_.last = ForcePassStats{};
  Clock::time_point t = Clock::now();
  zero_forces(store_);
  const Domain& d = settings_.domain;
  const double dt = settings_.dt;
  if (record) {
    contacts_.records.clear();
    compute_pair_forces(store_, nl_, d, materials_, dt, update, c_.last, contacts_);
    lap(timers_, Phase::kPairForces, t);
    movers_.compute(store_, nl_, d, materials_, dt, update, c_.last, contacts_);
    lap(timers_, Phase::kMoverForces, t);
    compute_wall_forces(store_, walls_, wall_cand_, materials_, dt, update, c_.last, contacts_);
  } else {
    compute_pair_forces(store_, nl_, d, materials_, dt, update, c_.last);
    lap(timers_, Phase::kPairForces, t);
    movers_.compute(store_, nl_, d, materials_, dt, update, c_.last);
    lap(timers_, Phase::kMoverForces, t);
    compute_wall_forces(store_, walls_, wall_cand_, materials_, dt, update, c_.last);
  }
  lap(timers_, Phase::kWallForces, t);
  add_gravity(store_, settings_.gravity);
  if (settings_.viscous > 0) add_viscous(store_, settings_.viscous);
  apply_freeze(store_);
  lap(timers_, Phase::kBodyForces, t);
}

std::vector<ContactRecord> Simulation::contacts_now() const {
  if (nl_.row_start.empty()) return {};  // no lists before the first build
  ParticleStore s = store_;              // the passes write forces, flags and histories: work on copies
  NeighborList nl = nl_;
  nl.reserve_slots();  // a copy keeps only the size
  MoverContacts movers = movers_;
  ForcePassStats st;
  ContactBuffer sink;
  const Domain& d = settings_.domain;
  const double dt = settings_.dt;
  compute_pair_forces(s, nl, d, materials_, dt, false, st, sink);
  movers.compute(s, nl, d, materials_, dt, false, st, sink);
  compute_wall_forces(s, walls_, wall_cand_, materials_, dt, false, st, sink);
  return std::move(sink.records);
}

void Simulation::step() {
  if (!ready_) setup();
  Clock::time_point t = Clock::now();
  const double dt = settings_.dt, dtf = 0.5 * dt;
  const std::size_t n = store_.n_owned();
  const bool count_movers = settings_.movers_trigger_rebuild;
  const Domain& d = settings_.domain;
  double drift2 = 0;
  bool mover_out = false, non_finite = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double dtfm = dtf / store_.mass[i];
    store_.v[i] += dtfm * store_.f[i];
    store_.x[i] += dt * store_.v[i];
    const double dtir = dtf / (0.4 * store_.mass[i] * store_.radius[i] * store_.radius[i]);
    store_.w[i] += dtir * store_.t[i];
    // Skin criterion in the same pass; movers only count in the LIGGGHTS-compatible schedule.
    const double d2 = (store_.x[i] - store_.x_at_build[i]).squaredNorm();
    const bool mover = store_.mover(i);
    if ((count_movers || !mover) && d2 > drift2) drift2 = d2;
    non_finite |= std::isnan(d2);  // NaN compares false: a rebuild is forced so that check_lost reports it
    // Movers skip the skin criterion, so they are checked against the box instead (the top is open). In
    // LIGGGHTS' schedule they count in it and leave at the next regular rebuild, as in LIGGGHTS.
    if (mover && !count_movers)
      for (int a = 0; a < 3; ++a)
        if (!d.periodic[a] && (store_.x[i][a] < d.lo[a] || (store_.x[i][a] > d.hi[a] && a != 2)))
          mover_out = true;
  }
  max_drift2_ = drift2;
  mover_left_box_ = mover_out || non_finite;
  lap(timers_, Phase::kKickDrift, t);
  if (needs_rebuild()) {
    rebuild();
    lap(timers_, Phase::kNeighbor, t);
  } else {
    ex_->forward(store_, dt);
    images_.update(store_);
    lap(timers_, Phase::kHalo, t);
  }
  for (auto& hook : before_force_) hook(*this);
  lap(timers_, Phase::kBeforeForce, t);
  const std::uint64_t next = c_.step + 1;
  bool record = false;
  for (const Observer& o : observers_) record |= o.due(next);
  compute_forces(true, record);
  c_.stale_springs += c_.last.stale_springs;
  t = Clock::now();
  if (record)
    for (const Observer& o : observers_)
      if (o.due(next)) o.fn(*this, contacts_.records);
  lap(timers_, Phase::kObservers, t);
  const std::size_t m = store_.n_owned();
  for (std::size_t i = 0; i < m; ++i) {
    const double dtfm = dtf / store_.mass[i];
    store_.v[i] += dtfm * store_.f[i];
    const double dtir = dtf / (0.4 * store_.mass[i] * store_.radius[i] * store_.radius[i]);
    store_.w[i] += dtir * store_.t[i];
  }
  ++c_.step;
  c_.time = c_.dt_time0 + static_cast<double>(c_.step - c_.dt_step0) * dt;  // no drift from repeated sums
  lap(timers_, Phase::kKick, t);
  for (auto& hook : after_step_) hook(*this);
  lap(timers_, Phase::kAfterStep, t);
}

void Simulation::run(std::uint64_t n, const std::function<void(const Simulation&)>& each) {
  if (!ready_) setup();
  for (std::uint64_t k = 0; k < n; ++k) {
    step();
    if (each) each(*this);
  }
}

}  // namespace sid
