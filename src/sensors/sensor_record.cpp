#include "sensors/sensor_record.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sensors/paper_wavefront.h"
#include "sensors/wave_profiles.h"

namespace sid {

SensorRecord::SensorRecord(const SensorGeometry& g, const SensorSettings& set, double base_radius,
                           std::uint64_t every, double interval_s)
    : geo_(g), set_(set), base_r_(base_radius), every_(every), interval_(interval_s) {
  det_.assign(static_cast<std::size_t>(geo_.sensors()), SensorDetector{});
  for (double x : set_.series_x_R) {
    const int c = static_cast<int>(std::floor(x * base_r_ / geo_.pitch()));
    if (geo_.columns() > 0) series_cols_.push_back(std::clamp(c, 0, geo_.columns() - 1));
  }
  std::sort(series_cols_.begin(), series_cols_.end());  // two positions in one column: one series
  series_cols_.erase(std::unique(series_cols_.begin(), series_cols_.end()), series_cols_.end());
  series_.assign(series_cols_.size(), {});
}

void SensorRecord::add(double t, const std::vector<SensorSample>& all) {
  const std::size_t n = std::min(all.size(), det_.size());
  for (std::size_t k = 0; k < n; ++k) det_[k].add(t, all[k], set_.detect);
  if (!series_cols_.empty() && added_ % std::max(1, set_.series_every) == 0 && n == det_.size())
    for (std::size_t k = 0; k < series_cols_.size(); ++k)
      for (int r = 0; r < geo_.rows(); ++r) {
        const SensorSample& a = all[series_cols_[k] * geo_.rows() + r];
        const double row[kSeriesWidth] = {t,
                                          static_cast<double>(a.count),
                                          a.force_abs,
                                          a.force[0],
                                          a.force[2],
                                          a.velocity[0],
                                          a.velocity[2],
                                          a.overlap,
                                          a.stress[0],
                                          a.stress[2],
                                          a.stress[4],
                                          a.coordination};
        series_[k].insert(series_[k].end(), row, row + kSeriesWidth);
      }
  ++added_;
}

void SensorRecord::finish() {
  for (SensorDetector& d : det_) d.finish(set_.detect);
}

double SensorRecord::front_x() const {
  double front = geo_.x_edge(0);
  for (int c = 0; c < geo_.columns(); ++c)
    for (int r = 0; r < geo_.rows(); ++r)
      if (at(c, r).arrival_time >= 0) front = std::max(front, column_centre(c));
  return front;
}

SpeedFit SensorRecord::row_fit(int row, const double range[2], bool arrival) const {
  std::vector<double> t, x;
  for (int c = 0; c < geo_.columns(); ++c) {
    const double xc = column_centre(c);
    const double xr = (xc - geo_.x_edge(0)) / base_r_;
    if (xr < range[0] || xr > range[1]) continue;
    const SensorDetector& d = at(c, row);
    t.push_back(arrival ? d.arrival_time : d.peak_time);
    x.push_back(xc);
  }
  return fit_speed(t, x);
}

nlohmann::json SensorRecord::results() const {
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
  int big = 0;  // sensors whose mean overlap went beyond 1 % R (the small-strain validity line)
  for (const SensorDetector& d : det_) big += d.delta_m > 0.01 * base_r_;
  return {{"sensor_pitch_m", geo_.pitch()},
          {"overlaps_above_1pct_R", det_.empty() ? 0.0 : static_cast<double>(big) / det_.size()},
          {"columns", geo_.columns()},
          {"rows", geo_.rows()},
          {"grain_line_m", geo_.grain_line()},
          {"sample_every_steps", every_},
          {"sample_interval_s", interval_},
          {"membership", set_.rule == SensorMembership::kWhole ? "whole" : "centre"},
          {"cw_range_R", {set_.cw_range[0], set_.cw_range[1]}},
          {"cp_range_R", {set_.cp_range[0], set_.cp_range[1]}},
          {"c_w_over_rows", mean_sd(cw)},
          {"c_p_over_rows", mean_sd(cp)},
          {"per_row", rows},
          {"region", region_json()},
          {"blast_loading", to_json(blast_loading(*this))},
          {"wavefront_angle", to_json(wavefront_angle(*this))},
          {"paper_wavefront", paper_wavefront_json()}};
}

nlohmann::json SensorRecord::paper_wavefront_json() const {
  // The paper's beds are 160 R deep: its script's columns on such a bed, whatever this bed's depth.
  const int paper_rows = static_cast<int>(std::lround(160.0 * base_r_ / geo_.pitch()));
  return {
      {"rule",
       "max over the run of each sensor's mean |F| (overlap, speed), mean over the depth rows but the 3 at "
       "the floor, for the lateral columns 3 .. Z-2 from the piston wall; F_m = sum / Z (the authors' "
       "analysis script, docs/measurements.md)"},
      {"this_bed", to_json(paper_wavefront(*this))},
      {"paper_bed", to_json(paper_wavefront(*this, paper_rows))}};
}

double SensorRecord::c_p_now() const {
  std::vector<double> v;
  for (int r = 0; r < geo_.rows(); ++r)
    if (const SpeedFit f = row_fit(r, set_.cp_range, false); f.ok()) v.push_back(f.speed);
  double m = 0;
  for (double a : v) m += a;
  return v.empty() ? 0.0 : m / static_cast<double>(v.size());
}

nlohmann::json SensorRecord::region_json() const {
  const ColumnRange reg = measurement_region(*this);
  nlohmann::json j = to_json(depth_profile(*this));
  j["columns"] = {reg.begin, reg.end};
  j["x_over_R"] = {reg.end > reg.begin ? (column_centre(reg.begin) - geo_.x_edge(0)) / base_r_ : 0.0,
                   reg.end > reg.begin ? (column_centre(reg.end - 1) - geo_.x_edge(0)) / base_r_ : 0.0};
  return j;
}

void SensorRecord::restore_series(const nlohmann::json& j) {
  auto v = j.get<std::vector<std::vector<double>>>();
  if (v.size() != series_cols_.size())
    throw std::invalid_argument("the checkpoint's sensor time series are of other columns than series_x_R");
  series_ = std::move(v);
}

nlohmann::json SensorRecord::state() const {
  nlohmann::json d = nlohmann::json::array();
  for (const SensorDetector& s : det_) d.push_back(s.to_json());
  return d;
}

void SensorRecord::restore(const nlohmann::json& d) {
  if (d.size() != det_.size())
    throw std::invalid_argument("the checkpoint's sensor grid differs from this one");
  for (std::size_t k = 0; k < det_.size(); ++k) det_[k] = SensorDetector::from_json(d[k]);
  added_ = det_.empty() ? 0 : det_.front().samples;
}

}  // namespace sid
