#include "sensors/sensor_reducer.h"

#include <algorithm>
#include <cmath>

namespace sid {

std::uint64_t sensor_sampling_steps(double pitch, double wave_speed, double dt) {
  const double crossing = pitch / std::max(wave_speed, 1e-12);
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::floor(crossing / 10.0 / dt)));
}

SensorReducer::SensorReducer(const Simulation& sim, const SensorSettings& set, double base_radius,
                             double wave_speed, SensorQuanta quanta, double grain_line)
    : set_(set), base_r_(base_radius), q_(quanta) {
  const Domain& d = sim.settings().domain;
  width_ = d.length(1);
  const double pitch = sensor_pitch(set, base_radius);
  // The grain line: surface cells of 8 R (the authors' 1 cm at R = 1.25 mm), their tops reduced over ranks.
  Communicator& cm = sim.exchange().comm();
  if (std::isnan(grain_line)) {
    std::vector<double> tops =
        surface_cell_tops(sim.store(), d.lo[0], d.hi[0], d.lo[1], d.hi[1], 8.0 * base_radius);
    cm.max(tops);
    grain_line = grain_line_from_cells(tops);
  }
  geo_ = SensorGeometry(d.lo[0], d.hi[0], d.lo[2], grain_line, pitch);
  every_ = set.every > 0 ? set.every : sensor_sampling_steps(pitch, wave_speed, sim.settings().dt);
  root_ = cm.rank() == 0;
  if (root_) det_.assign(static_cast<std::size_t>(geo_.sensors()), SensorDetector{});
  t0_ = sim.counters().time;
}

void SensorReducer::attach(Simulation& sim) {
  sim.add_contact_observer(every_, [this](const Simulation& s, const std::vector<ContactRecord>& records) {
    const ParticleStore& p = s.store();
    sums_.reset(p.n_owned());
    for (const ContactRecord& c : records) {
      if (c.j < 0) continue;  // walls: not particle-particle contacts (the authors' dump local has none)
      // Each owned side takes its half of the pair virial, (x_i - x_j) (x) F_i, the same for both sides.
      const Vec3& b = c.branch;
      const Vec3& f = c.force_i;
      const double v[6] = {b[0] * f[0], b[1] * f[1], b[2] * f[2], b[0] * f[1], b[0] * f[2], b[1] * f[2]};
      for (const std::int32_t k : {c.i, c.j}) {
        if (static_cast<std::size_t>(k) >= p.n_owned()) continue;
        sums_.overlap_sum[k] += c.overlap;
        ++sums_.contacts[k];
        for (int a = 0; a < 6; ++a) sums_.virial[k][a] += 0.5 * v[a];
      }
    }
  });
  sim.add_after_step([this](const Simulation& s) {
    if (s.counters().step % every_ == 0) sample(s);
  });
}

void SensorReducer::sample(const Simulation& sim) {
  DomainExchange& ex = sim.exchange();
  Communicator& cm = ex.comm();
  const std::vector<double> faces = ex.slab_faces();
  const int rank = cm.rank();
  // This rank's whole columns: the slab faces sit on column edges.
  auto column_at = [&](double x) {
    return static_cast<int>(std::llround((x - geo_.x_edge(0)) / geo_.pitch()));
  };
  const int c_begin = std::clamp(column_at(faces[rank]), 0, geo_.columns());
  const int c_end =
      rank + 1 == cm.size() ? geo_.columns() : std::clamp(column_at(faces[rank + 1]), 0, geo_.columns());
  if (sums_.contacts.size() != sim.store().n_owned()) sums_.reset(sim.store().n_owned());
  const std::vector<SensorSample> mine =
      sample_sensors(sim.store(), sums_, geo_, set_.rule, c_begin, c_end, width_, q_);
  const std::vector<SensorSample> all = cm.gather(mine);  // rank order = column order
  if (!root_) return;
  const double t = sim.counters().time - t0_;
  const std::size_t n = std::min(all.size(), det_.size());
  for (std::size_t k = 0; k < n; ++k) det_[k].add(t, all[k], set_.detect);
}

void SensorReducer::finish() {
  for (SensorDetector& d : det_) d.finish(set_.detect);
}

double SensorReducer::front_x() const {
  double front = geo_.x_edge(0);
  for (int c = 0; c < geo_.columns(); ++c)
    for (int r = 0; r < geo_.rows(); ++r)
      if (!det_.empty() && det_[c * geo_.rows() + r].arrival_time >= 0)
        front = std::max(front, 0.5 * (geo_.x_edge(c) + geo_.x_edge(c + 1)));
  return front;
}

SpeedFit SensorReducer::row_fit(int row, const double range[2], bool arrival) const {
  std::vector<double> t, x;
  for (int c = 0; c < geo_.columns(); ++c) {
    const double xc = 0.5 * (geo_.x_edge(c) + geo_.x_edge(c + 1));
    const double xr = (xc - geo_.x_edge(0)) / base_r_;
    if (xr < range[0] || xr > range[1]) continue;
    const SensorDetector& d = det_[c * geo_.rows() + row];
    t.push_back(arrival ? d.arrival_time : d.peak_time);
    x.push_back(xc);
  }
  return fit_speed(t, x);
}

nlohmann::json SensorReducer::results() const {
  if (!root_) return {};
  auto fit_json = [](const SpeedFit& f) {
    return nlohmann::json{{"speed_m_per_s", f.speed},
                          {"stderr_m_per_s", f.stderr_speed},
                          {"points", f.points},
                          {"outliers_dropped", f.dropped}};
  };
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> cw, cp;
  for (int r = 0; r < geo_.rows(); ++r) {
    const SpeedFit w = row_fit(r, set_.cw_range, false), p = row_fit(r, set_.cp_range, false);
    const SpeedFit pa = row_fit(r, set_.cp_range, true);
    if (w.ok()) cw.push_back(w.speed);
    if (p.ok()) cp.push_back(p.speed);
    // Depth of the row's middle below the grain line, in R.
    const double depth = (geo_.grain_line() - 0.5 * (geo_.z_edge(r) + geo_.z_edge(r + 1))) / base_r_;
    rows.push_back(
        {{"depth_over_R", depth}, {"c_w", fit_json(w)}, {"c_p", fit_json(p)}, {"c_p_arrival", fit_json(pa)}});
  }
  auto mean_sd = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    for (double a : v) m += a;
    if (!v.empty()) m /= static_cast<double>(v.size());
    for (double a : v) s += (a - m) * (a - m);
    return nlohmann::json{{"mean", m},
                          {"sd", v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0},
                          {"rows", v.size()}};
  };
  return {{"sensor_pitch_m", geo_.pitch()},
          {"columns", geo_.columns()},
          {"rows", geo_.rows()},
          {"grain_line_m", geo_.grain_line()},
          {"sample_every_steps", every_},
          {"membership", set_.rule == SensorMembership::kWhole ? "whole" : "centre"},
          {"c_w_over_rows", mean_sd(cw)},
          {"c_p_over_rows", mean_sd(cp)},
          {"per_row", rows}};
}

nlohmann::json SensorReducer::state() const {
  nlohmann::json d = nlohmann::json::array();
  for (const SensorDetector& s : det_) d.push_back(s.to_json());
  return {{"t0", t0_}, {"grain_line_m", geo_.grain_line()}, {"detectors", d}};
}

void SensorReducer::restore(const nlohmann::json& j) {
  t0_ = j.at("t0").get<double>();
  if (!root_) return;
  const nlohmann::json& d = j.at("detectors");
  if (d.size() != det_.size())
    throw std::invalid_argument("the checkpoint's sensor grid differs from this one");
  for (std::size_t k = 0; k < det_.size(); ++k) det_[k] = SensorDetector::from_json(d[k]);
}

}  // namespace sid
