#include "channel/impact_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sensors/wave_profiles.h"
#include "sensors/wave_profiles.h"
#include "theory/sound_speed.h"

namespace sid {

ImpactStart start_impact(Simulation& sim, Communicator& comm, const ImpactSpec& spec, double base_radius,
                         const std::vector<double>& species_density) {
  ParticleStore& s = sim.store();
  const Domain& d = sim.settings().domain;
  const double raft = spec.raft_height > 0 ? spec.raft_height : 1.6 * base_radius;
  const double strip = spec.strip_width > 0 ? spec.strip_width : 2.0 * base_radius;
  // `velocity all set 0 0 0` and `run 1`: the settled bed at rest, its settling spins kept as the decks do.
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    s.v[i].setZero();
    if (!spec.keep_spins) s.w[i].setZero();
  }
  sim.mark_dirty();
  sim.step();
  // `fix freeze` on the raft (a prepared bed froze it already: the same rule only adds grains), then
  // `velocity pistons set v0`: the strip at every height, its raft grains becoming the sliding driver.
  ImpactStart st;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (s.x[i][2] < d.lo[2] + raft) {
      s.flags[i] |= kFrozen;
      s.v[i].setZero();
    }
    st.raft += s.frozen(i);
    if (s.x[i][0] < d.lo[0] + strip) {
      s.v[i] = Vec3(spec.v0, 0, 0);
      const double r = s.radius[i];
      s.mass[i] = 4.0 / 3.0 * M_PI * r * r * r * spec.density_ratio * species_density[s.species[i]];
      ++st.strip;
      st.strip_movers += s.frozen(i);
    }
  }
  std::int64_t counts[3] = {st.strip, st.strip_movers, st.raft};
  comm.sum(std::span<std::int64_t>(counts, 3));
  st.strip = counts[0], st.strip_movers = counts[1], st.raft = counts[2];
  sim.mark_dirty();  // movers are classified and the setup pass runs at the next step
  return st;
}

double free_kinetic_energy(const Simulation& sim, Communicator& comm, double quantum) {
  const ParticleStore& s = sim.store();
  std::int64_t q = 0;  // whole quanta per grain: the same total on any rank count, so the same end step
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (s.frozen(i)) continue;
    const double r = s.radius[i];
    const double inertia = 0.4 * s.mass[i] * r * r;
    const double ke = 0.5 * s.mass[i] * s.v[i].squaredNorm() + 0.5 * inertia * s.w[i].squaredNorm();
    q += std::llround(ke / quantum);
  }
  return static_cast<double>(comm.sum_all(q)) * quantum;
}

double wave_front_x(const Simulation& sim, Communicator& comm, double v_front) {
  const ParticleStore& s = sim.store();
  double front = -1e300;
  const double v2 = v_front * v_front;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (!s.frozen(i) && s.v[i].squaredNorm() > v2) front = std::max(front, s.x[i][0]);
  return comm.max_all(front);
}

double impact_wave_speed(const ImpactSpec& spec, const std::vector<Species>& species,
                         const SimulationSettings& settings) {
  // The sensors sample at least 10 times while the front crosses one: the front moves at about v0 in a DSW,
  // at the sound speed c0 (paper eq. 5 at the floor depth) when v0 < c0.
  const Species& s0 = species.front();
  const double g = std::max(settings.gravity.norm(), 1e-12);
  const double c0 = theory::sound_speed_at_depth(s0.youngs_modulus, s0.poisson_ratio, s0.density, s0.radius,
                                                 0.6, g, settings.domain.length(2));
  return std::max(spec.v0, c0);
}

double impact_time_limit(const ImpactSpec& spec, const SimulationSettings& settings) {
  const double g = std::max(settings.gravity.norm(), 1e-12);
  const Domain& d = settings.domain;
  return spec.max_time > 0 ? spec.max_time
                           : 3.0 * d.length(0) / spec.v0 + 10.0 * std::sqrt(2.0 * d.length(2) / g);
}

std::uint64_t impact_check_steps(double dt) {
  // Every 0.2 ms of simulated time: the front advances about one sensor pitch at 10 m/s.
  return std::max<std::uint64_t>(10, static_cast<std::uint64_t>(std::llround(2e-4 / dt)));
}

SensorQuanta impact_sensor_quanta(const Species& s0, double v0) {
  // Sensor sums in quanta of 2^-40 of a wave-scale force (Hertz at 1 % R overlap) and of v0.
  const double e_eq = s0.youngs_modulus / (2.0 * (1.0 - s0.poisson_ratio * s0.poisson_ratio));
  const double k_hertz = 4.0 / 3.0 * e_eq * std::sqrt(0.5 * s0.radius);
  return sensor_quanta(s0.radius, k_hertz * std::pow(0.01 * s0.radius, 1.5), std::max(v0, 1.0));
}

ImpactStage::ImpactStage(const ImpactSpec& spec, const Simulation& sim, Communicator& comm,
                         const std::vector<Species>& species, std::uint64_t step_limit,
                         std::optional<SensorSettings> sensors)
    : spec_(spec),
      comm_(comm),
      base_r_(species.front().radius),
      step_limit_(step_limit),
      sensor_settings_(std::move(sensors)) {
  const double base_radius = base_r_;
  for (const Species& sp : species) density_.push_back(sp.density);
  const SimulationSettings& st = sim.settings();
  const Domain& d = st.domain;
  x_lo_ = d.lo[0];
  x_hi_ = d.hi[0];
  const double g = std::max(st.gravity.norm(), 1e-12);
  // Moving faster than this: reached by the wave (a settled bed at rest creeps far slower).
  v_front_ = 1e-3 * spec.v0 + 0.1 * std::sqrt(g * base_radius);
  max_time_ = impact_time_limit(spec, st);
  block_ = impact_check_steps(st.dt);
  dt_ = st.dt;
  wave_speed_ = impact_wave_speed(spec, species, st);
  const Species& s0 = species.front();
  quanta_ = impact_sensor_quanta(s0, spec.v0);
  // A base grain at v0 holds ~5e12 quanta: 600k of them fit in 63 bits; resolution far below any threshold.
  const double m_base = 4.0 / 3.0 * M_PI * std::pow(base_radius, 3) * density_.front();
  ke_quantum_ = 1e-13 * m_base * spec.v0 * spec.v0;
}

void ImpactStage::enter(Simulation& sim) {
  if (probe_) {  // the settled bed as it was poured: the reference of the dilation
    start_packing_ = to_json(probe_(sim));
    const Domain& d = sim.settings().domain;
    const SensorGeometry columns(d.lo[0], d.hi[0], d.lo[2], d.hi[2],
                                 sensor_pitch(sensor_settings_.value_or(SensorSettings{}), base_r_));
    markers_ = pick_surface_markers(sim.store(), columns, comm_);
  }
  start_ = start_impact(sim, comm_, spec_, base_r_, density_);
  t0_ = sim.counters().time;
  if (sensor_settings_) {
    sim.setup();  // the setup pass the next step would run: the sensors' t = 0 sample reads its forces
    sensors_ = std::make_unique<SensorReducer>(sim, *sensor_settings_, base_r_, wave_speed_, quanta_);
    sensors_->attach(sim, true);
  }
  if (on_start_) on_start_(sim);
}

std::uint64_t ImpactStage::sensor_every() const {
  if (!sensor_settings_) return 0;
  if (sensor_settings_->every > 0) return sensor_settings_->every;
  return sensor_sampling_steps(sensor_pitch(*sensor_settings_, base_r_), wave_speed_, dt_);
}

void ImpactStage::resume(Simulation& sim) {
  if (!sensor_settings_) return;
  if (!saved_sensors_.is_object())
    throw std::invalid_argument("the checkpoint holds no sensor grid to continue");
  sensors_ = std::make_unique<SensorReducer>(sim, *sensor_settings_, base_r_, wave_speed_, quanta_,
                                             saved_sensors_.at("grain_line_m").get<double>());
  sensors_->restore(saved_sensors_);
  sensors_->attach(sim, false);
}

void ImpactStage::leave(Simulation& sim) {
  if (sensors_) sensors_->finish();
  if (!probe_ || !start_packing_.is_object()) return;
  const DepthPacking start = depth_packing_from_json(start_packing_), end = probe_(sim);
  const std::vector<double> tops = marker_tops_now(sim.store(), markers_, comm_);
  if (comm_.rank() != 0) return;
  const Domain& d = sim.settings().domain;
  const double pitch = sensor_pitch(sensor_settings_.value_or(SensorSettings{}), base_r_);
  const SensorGeometry columns(d.lo[0], d.hi[0], d.lo[2], d.hi[2], pitch);
  const ColumnRange region = measurement_region(columns);
  dilation_ = to_json(dilation_profile(start, end, base_r_));
  dilation_["height_change"] =
      height_change(markers_, tops, columns.columns(), region.begin, region.end, base_r_);
  dilation_["start_packing"] = start_packing_;
  dilation_["end_packing"] = to_json(end);
}

std::uint64_t ImpactStage::block_steps(const Simulation& sim) const {
  if (step_limit_ == 0) return block_;
  const std::uint64_t step = sim.counters().step;
  return step >= step_limit_ ? 0 : std::min(block_, step_limit_ - step);
}

bool ImpactStage::done(Simulation& sim) {
  t_now_ = sim.counters().time;
  const double x = wave_front_x(sim, comm_, v_front_);
  // The farthest point the wave has reached, recorded when it advances.
  if (x >= x_lo_ && (front_.empty() || x > front_.back().second)) front_.push_back({t_now_ - t0_, x});
  last_ke_ = free_kinetic_energy(sim, comm_, ke_quantum_);
  peak_ke_ = std::max(peak_ke_, last_ke_);
  const std::int64_t movers = comm_.sum_all(static_cast<std::int64_t>(
      std::count_if(sim.store().flags.begin(), sim.store().flags.begin() + sim.store().n_owned(),
                    [](std::uint8_t f) { return (f & kMover) != 0; })));
  const double reach = front_.empty() ? x_lo_ : front_.back().second;
  const bool arrived = reach >= x_hi_ - 4.0 * base_r_;
  const bool landed = last_ke_ < spec_.landed_fraction * peak_ke_;
  char why[200];
  if (arrived && landed && movers == 0) {
    std::snprintf(
        why, sizeof why,
        "the wave reached the far end, the driver left, the free kinetic energy fell to %.2g %% of its "
        "peak",
        100.0 * last_ke_ / peak_ke_);
  } else if (t_now_ - t0_ >= max_time_) {
    std::snprintf(why, sizeof why, "time limit %.4g s (front at %.4g m%s)", max_time_, reach,
                  arrived ? ", lofted grains still moving" : ", short of the far end");
  } else if (step_limit_ > 0 && sim.counters().step >= step_limit_) {
    std::snprintf(why, sizeof why, "step limit %llu ([run] steps; front at %.4g m)",
                  static_cast<unsigned long long>(step_limit_), reach);
  } else {
    return false;
  }
  reason_ = why;
  return true;
}

double ImpactStage::steps_left(std::uint64_t in_block) const {
  // Until the driver leaves (L / v0), plus the landing time: a rough guide, capped by the limits.
  const double expected = std::min(max_time_, 1.2 * (x_hi_ - x_lo_) / spec_.v0);
  const double dt_block =
      front_.size() > 1 ? (front_[1].first - front_[0].first) / static_cast<double>(block_) : 0;
  if (dt_block <= 0) return -1;
  return (expected - (t_now_ - t0_)) / dt_block - static_cast<double>(in_block);
}

double ImpactStage::front_speed(double* stderr_out) const {
  // Least squares of front position against time over the middle half of the channel (the DSW).
  const double L = x_hi_ - x_lo_, a = x_lo_ + 0.25 * L, b = x_hi_ - 0.25 * L;
  double n = 0, st = 0, sx = 0, stt = 0, stx = 0;
  for (const auto& [t, x] : front_)
    if (x >= a && x <= b) n += 1, st += t, sx += x, stt += t * t, stx += t * x;
  if (n < 3) return 0;
  const double den = n * stt - st * st;
  if (den <= 0) return 0;
  const double slope = (n * stx - st * sx) / den, icpt = (sx - slope * st) / n;
  if (stderr_out) {
    double ss = 0;
    for (const auto& [t, x] : front_)
      if (x >= a && x <= b) ss += (x - icpt - slope * t) * (x - icpt - slope * t);
    *stderr_out = std::sqrt(ss / (n - 2) / (stt - st * st / n));
  }
  return slope;
}

std::string ImpactStage::status() const {
  if (front_.empty()) return {};
  char speed[64] = "";
  if (const double c = front_speed(); c > 0) std::snprintf(speed, sizeof speed, ", c_front %.3g m/s", c);
  char sensed[96] = "";  // the sensors' arrival front (rank 0, where the progress line is printed)
  if (sensors_ && sensors_->root()) {
    const int n = std::snprintf(sensed, sizeof sensed, ", sensors at %.0f R",
                                (sensors_->record().front_x() - x_lo_) / base_r_);
    if (const double cp = sensors_->record().c_p_now(); cp > 0 && n > 0)
      std::snprintf(sensed + n, sizeof sensed - n, ", c_p %.3g m/s", cp);
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "front %.4g m (%.0f R)%s%s, free KE %.3g J", front_.back().second,
                (front_.back().second - x_lo_) / base_r_, speed, sensed, last_ke_);
  return buf;
}

nlohmann::json ImpactStage::state() const {
  nlohmann::json f = nlohmann::json::array();
  for (const auto& [t, x] : front_) f.push_back({t, x});
  nlohmann::json j = {{"t0", t0_},
                      {"peak_kinetic_J", peak_ke_},
                      {"front", f},
                      {"strip", start_.strip},
                      {"strip_movers", start_.strip_movers},
                      {"raft", start_.raft}};
  if (sensors_) j["sensors"] = sensors_->state();
  if (start_packing_.is_object())
    j["dilation_start"] = {{"packing", start_packing_}, {"markers", to_json(markers_)}};
  return j;
}

void ImpactStage::restore(const nlohmann::json& j) {
  t0_ = j.at("t0").get<double>();
  peak_ke_ = j.at("peak_kinetic_J").get<double>();
  front_.clear();
  for (const auto& p : j.at("front")) front_.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
  start_.strip = j.at("strip").get<std::int64_t>();
  start_.strip_movers = j.at("strip_movers").get<std::int64_t>();
  start_.raft = j.at("raft").get<std::int64_t>();
  if (j.contains("sensors")) saved_sensors_ = j.at("sensors");
  if (j.contains("dilation_start")) {
    start_packing_ = j.at("dilation_start").at("packing");
    markers_ = surface_markers_from_json(j.at("dilation_start").at("markers"));
  }
}

}  // namespace sid
