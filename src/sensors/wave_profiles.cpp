#include "sensors/wave_profiles.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sid {

ColumnRange measurement_region(const SensorRecord& rec) {
  return measurement_region(rec.geometry());
}

ColumnRange measurement_region(const SensorGeometry& g) {
  const double lo = g.x_edge(0), L = g.x_edge(g.columns()) - lo;
  ColumnRange r{g.columns(), 0};
  for (int c = 0; c < g.columns(); ++c) {
    const double x = 0.5 * (g.x_edge(c) + g.x_edge(c + 1)) - lo;
    if (x >= 0.25 * L && x <= 0.75 * L) r.begin = std::min(r.begin, c), r.end = std::max(r.end, c + 1);
  }
  if (r.end <= r.begin) r = {0, 0};
  return r;
}

Spread spread_of(const std::vector<double>& v) {
  Spread s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double a : v) s.mean += a;
  s.mean /= s.n;
  double ss = 0;
  for (double a : v) ss += (a - s.mean) * (a - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  return s;
}

namespace {

double row_depth_over_R(const SensorRecord& rec, int r) {
  const SensorGeometry& g = rec.geometry();
  return (g.grain_line() - 0.5 * (g.z_edge(r) + g.z_edge(r + 1))) / rec.base_radius();
}

}  // namespace

DepthProfile depth_profile(const SensorRecord& rec) {
  const SensorGeometry& g = rec.geometry();
  const ColumnRange reg = measurement_region(rec);
  DepthProfile p;
  std::vector<double> all[6];  // peak, filtered, delta_m, delta_0, v_m, ratio over the region
  int both = 0, differ = 0;
  for (int r = 0; r < g.rows(); ++r) {
    std::vector<double> v[5];
    for (int c = reg.begin; c < reg.end; ++c) {
      const SensorDetector& d = rec.at(c, r);
      if (d.samples == 0 || d.delta_0 <= 0) continue;  // an empty sensor (no member grains in contact)
      if (d.peak_time >= 0) v[0].push_back(d.peak_force);
      if (d.filtered_time >= 0) v[1].push_back(d.filtered_force);
      v[2].push_back(d.delta_m), v[3].push_back(d.delta_0), v[4].push_back(d.v_m);
      all[5].push_back(d.delta_m / d.delta_0);
      if (d.peak_time >= 0 && d.filtered_time >= 0) {
        ++both;
        if (std::abs(d.peak_time - d.filtered_time) > 2.0 * rec.sample_interval()) ++differ;
      }
    }
    for (int k = 0; k < 5; ++k) all[k].insert(all[k].end(), v[k].begin(), v[k].end());
    p.rows.push_back({row_depth_over_R(rec, r), spread_of(v[0]), spread_of(v[1]), spread_of(v[2]),
                      spread_of(v[3]), spread_of(v[4])});
  }
  p.peak_force = spread_of(all[0]), p.filtered_force = spread_of(all[1]), p.delta_m = spread_of(all[2]);
  p.delta_0 = spread_of(all[3]), p.v_m = spread_of(all[4]), p.ratio = spread_of(all[5]);
  p.disagreeing_fraction = both > 0 ? static_cast<double>(differ) / both : 0.0;
  return p;
}

BlastLoading blast_loading(const SensorRecord& rec) {
  const SensorGeometry& g = rec.geometry();
  const ColumnRange reg = measurement_region(rec);
  BlastLoading b;
  for (int c = 0; c < g.columns(); ++c) {
    double sum = 0;
    int n = 0;
    for (int r = 0; r < g.rows(); ++r) {
      const SensorDetector& d = rec.at(c, r);
      if (d.samples > 0 && d.delta_0 > 0) sum += d.delta_m / d.delta_0, ++n;
    }
    b.x_over_R.push_back((rec.column_centre(c) - g.x_edge(0)) / rec.base_radius());
    b.ratio.push_back(n > 0 ? sum / n : -1.0);
  }
  std::vector<double> dsw;
  for (int c = reg.begin; c < reg.end; ++c)
    if (b.ratio[c] >= 0) dsw.push_back(b.ratio[c]);
  b.dsw = spread_of(dsw);
  if (b.dsw.n < 3) {
    b.none_reason = "fewer than 3 columns of the measurement region have a delta_0";
    return b;
  }
  // The blast-loading peak: the largest ratio ahead of the measurement region's end.
  int peak = -1;
  for (int c = 0; c < reg.end; ++c)
    if (b.ratio[c] >= 0 && (peak < 0 || b.ratio[c] > b.ratio[peak])) peak = c;
  const double band = b.dsw.mean + 3.0 * b.dsw.sd;
  b.peak_x_over_R = b.x_over_R[peak], b.peak_ratio = b.ratio[peak];
  if (b.ratio[peak] <= band) {
    b.none_reason = "delta_m/delta_0 never rises above the DSW band (mean + 3 sd): no blast-loading zone";
    return b;
  }
  if (peak >= reg.begin) {
    b.none_reason = "the largest delta_m/delta_0 lies inside the measurement region (outbursts?)";
    return b;
  }
  for (int c = peak + 1; c < g.columns(); ++c)
    if (b.ratio[c] >= 0 && std::abs(b.ratio[c] - b.dsw.mean) <= 3.0 * b.dsw.sd) {
      b.end_x_over_R = b.x_over_R[c];
      return b;
    }
  b.none_reason = "delta_m/delta_0 stays above the DSW band after its peak";
  return b;
}

WavefrontAngle wavefront_angle(const SensorRecord& rec) {
  const SensorGeometry& g = rec.geometry();
  const ColumnRange reg = measurement_region(rec);
  WavefrontAngle a;
  a.row_theta_deg.assign(static_cast<std::size_t>(std::max(0, g.rows() - 1)),
                         std::numeric_limits<double>::quiet_NaN());
  std::vector<std::array<double, 3>> pts;  // x, depth, t
  for (int c = reg.begin; c < reg.end; ++c)
    for (int r = 0; r < g.rows(); ++r)
      if (const SensorDetector& d = rec.at(c, r); d.arrival_time >= 0)
        pts.push_back({rec.column_centre(c), row_depth_over_R(rec, r) * rec.base_radius(), d.arrival_time});
  a.points = static_cast<int>(pts.size());
  if (a.points < 6) return a;
  // Normal equations of the plane fit (3 x 3, well conditioned after centring x and depth).
  double xm = 0, zm = 0;
  for (const auto& q : pts) xm += q[0], zm += q[1];
  xm /= a.points, zm /= a.points;
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& q : pts) {
    const Eigen::Vector3d row(1.0, q[0] - xm, q[1] - zm);
    N += row * row.transpose();
    rhs += row * q[2];
  }
  const Eigen::Vector3d p = N.ldlt().solve(rhs);
  if (!(p(1) > 0)) return a;
  a.speed = 1.0 / p(1);
  // Arrival later at depth (s > 0) means the surface leads: tan theta = -c s with theta > 0 when depth leads.
  a.theta_deg = std::atan(-a.speed * p(2)) * 180.0 / M_PI;
  // Per row: the mean delay of a row after removing the lateral travel x / c.
  std::vector<double> delay(g.rows(), 0.0);
  std::vector<int> n(g.rows(), 0);
  for (int c = reg.begin; c < reg.end; ++c)
    for (int r = 0; r < g.rows(); ++r)
      if (const SensorDetector& d = rec.at(c, r); d.arrival_time >= 0)
        delay[r] += d.arrival_time - (rec.column_centre(c) - xm) / a.speed, ++n[r];
  for (int r = 0; r + 1 < g.rows(); ++r) {
    if (n[r] == 0 || n[r + 1] == 0) continue;
    const double dz = (row_depth_over_R(rec, r + 1) - row_depth_over_R(rec, r)) * rec.base_radius();
    const double dt = delay[r + 1] / n[r + 1] - delay[r] / n[r];
    a.row_theta_deg[r] = std::atan(-a.speed * dt / dz) * 180.0 / M_PI;
  }
  return a;
}

nlohmann::json to_json(const Spread& s) {
  return {{"mean", s.mean}, {"sd", s.sd}, {"n", s.n}};
}

nlohmann::json to_json(const DepthProfile& p) {
  nlohmann::json rows = nlohmann::json::array();
  for (const DepthProfile::Row& r : p.rows)
    rows.push_back({{"depth_over_R", r.depth_over_R},
                    {"F_m_N", to_json(r.peak_force)},
                    {"F_m_filtered_N", to_json(r.filtered_force)},
                    {"delta_m_m", to_json(r.delta_m)},
                    {"delta_0_m", to_json(r.delta_0)},
                    {"v_m_m_per_s", to_json(r.v_m)}});
  return {{"F_m_N", to_json(p.peak_force)},
          {"F_m_filtered_N", to_json(p.filtered_force)},
          {"delta_m_m", to_json(p.delta_m)},
          {"delta_0_m", to_json(p.delta_0)},
          {"delta_m_over_delta_0", to_json(p.ratio)},
          {"v_m_m_per_s", to_json(p.v_m)},
          {"detectors_disagree_fraction", p.disagreeing_fraction},
          {"per_row", rows}};
}

nlohmann::json to_json(const BlastLoading& b) {
  nlohmann::json j = {{"x_over_R", b.x_over_R},
                      {"delta_m_over_delta_0", b.ratio},
                      {"dsw", to_json(b.dsw)},
                      {"peak_x_over_R", b.peak_x_over_R},
                      {"peak_delta_m_over_delta_0", b.peak_ratio}};
  if (b.end_x_over_R >= 0)
    j["end_x_over_R"] = b.end_x_over_R;
  else
    j["end_x_over_R"] = nullptr, j["none_reason"] = b.none_reason;
  return j;
}

nlohmann::json to_json(const WavefrontAngle& a) {
  nlohmann::json rows = nlohmann::json::array();
  for (double t : a.row_theta_deg) rows.push_back(std::isfinite(t) ? nlohmann::json(t) : nlohmann::json());
  if (!a.ok()) return {{"theta_deg", nullptr}, {"points", a.points}, {"between_rows_deg", rows}};
  return {{"theta_deg", a.theta_deg},
          {"arrival_speed_m_per_s", a.speed},
          {"points", a.points},
          {"between_rows_deg", rows}};
}

}  // namespace sid
