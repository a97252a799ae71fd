#include "sensors/dilation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace sid {

DepthPackingLayout depth_packing_layout(double surface, double floor, double bin, double x_lo, double x_hi,
                                        double max_cell_volume_sum) {
  DepthPackingLayout l{surface, bin, x_lo, x_hi, floor, 0, 0};
  l.bins = std::max(1, static_cast<int>(std::ceil((surface - floor) / bin - 1e-9)));
  l.quantum = std::max(max_cell_volume_sum, 1e-300) / std::ldexp(1.0, 60);  // no sum can overflow
  return l;
}

double region_surface(const ParticleStore& s, double x_lo, double x_hi, double y_lo, double y_hi, double cell,
                      Communicator& comm) {
  const int nx = std::max(1, static_cast<int>(std::floor((x_hi - x_lo) / cell)));
  const int ny = std::max(1, static_cast<int>(std::floor((y_hi - y_lo) / cell)));
  std::vector<double> top(static_cast<std::size_t>(nx) * ny, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const Vec3& x = s.x[i];
    if (s.frozen(i) || x[0] < x_lo || x[0] >= x_hi) continue;
    const int cx = std::min(nx - 1, static_cast<int>((x[0] - x_lo) / cell));
    const int cy = std::clamp(static_cast<int>((x[1] - y_lo) / cell), 0, ny - 1);
    double& t = top[static_cast<std::size_t>(cx) * ny + cy];
    t = std::max(t, x[2] + s.radius[i]);
  }
  comm.max(top);
  std::erase_if(top, [](double t) { return !std::isfinite(t); });
  if (top.empty()) return std::nan("");
  std::sort(top.begin(), top.end());
  const std::size_t n = top.size();
  return n % 2 ? top[n / 2] : 0.5 * (top[n / 2 - 1] + top[n / 2]);
}

std::vector<std::int64_t> depth_packing_sums(const ParticleStore& s, std::span<const double> cell_volume,
                                             const DepthPackingLayout& l) {
  std::vector<std::int64_t> v(3 * static_cast<std::size_t>(l.bins), 0);
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const Vec3& x = s.x[i];
    if (s.frozen(i) || x[0] < l.x_lo || x[0] >= l.x_hi || cell_volume[i] <= 0) continue;
    const double depth = l.surface - x[2];
    if (depth < 0) continue;  // lofted above the surface line: no depth
    const int b = std::min(l.bins - 1, static_cast<int>(depth / l.bin));
    const double r = s.radius[i];
    v[3 * b] += std::llround(4.0 / 3.0 * M_PI * r * r * r / l.quantum);
    v[3 * b + 1] += std::llround(cell_volume[i] / l.quantum);
    ++v[3 * b + 2];
  }
  return v;
}

DepthPacking finish_depth_packing(std::span<const std::int64_t> sums, const DepthPackingLayout& l) {
  DepthPacking p{l.surface, l.floor, l.bin, 0, {}, {}, {}};
  for (int b = 0; b < l.bins; ++b) {
    p.depth_top.push_back(b * l.bin);
    const std::int64_t vc = sums[3 * b + 1];
    p.phi.push_back(vc > 0 ? static_cast<double>(sums[3 * b]) / static_cast<double>(vc) : 0.0);
    p.count.push_back(sums[3 * b + 2]);
  }
  return p;
}

nlohmann::json to_json(const DepthPacking& p) {
  return {{"surface_m", p.surface},     {"floor_m", p.floor}, {"bin_m", p.bin},  {"bulk_phi0", p.bulk_phi0},
          {"depth_top_m", p.depth_top}, {"phi", p.phi},       {"cells", p.count}};
}

DepthPacking depth_packing_from_json(const nlohmann::json& j) {
  return {j.at("surface_m").get<double>(),
          j.at("floor_m").get<double>(),
          j.at("bin_m").get<double>(),
          j.value("bulk_phi0", 0.0),
          j.at("depth_top_m").get<std::vector<double>>(),
          j.at("phi").get<std::vector<double>>(),
          j.at("cells").get<std::vector<std::int64_t>>()};
}

DilationProfile dilation_profile(const DepthPacking& start, const DepthPacking& end, double base_radius) {
  DilationProfile d;
  const std::size_t n = std::min(start.phi.size(), end.phi.size());
  double s0 = 0, s1 = 0;
  for (std::size_t b = 0; b < n; ++b) {
    if (start.count[b] == 0 || end.count[b] == 0 || start.phi[b] <= 0) continue;  // no grains (raft)
    const double pct = (end.phi[b] - start.phi[b]) / start.phi[b] * 100.0;
    d.depth_mid_over_R.push_back((b + 0.5) * start.bin / base_radius);
    d.percent.push_back(pct);
    // Weighted by the start's cells: the region's mean change as its grains see it.
    const double w = static_cast<double>(start.count[b]);
    s0 += start.phi[b] * w, s1 += end.phi[b] * w;
    // z_SD: "the depth below the surface where the dilation profile last exceeds 1 %" (the deepest such bin).
    if (pct < -1.0) {
      d.z_sd_over_R = std::min((b + 1) * start.bin, start.surface - start.floor) / base_radius;
      d.reaches_floor = true;  // provisionally: the deepest bin so far
    } else {
      d.reaches_floor = false;
    }
  }
  d.mean_percent = s0 > 0 ? (s1 - s0) / s0 * 100.0 : 0.0;
  return d;
}

nlohmann::json to_json(const DilationProfile& d) {
  nlohmann::json j = {{"depth_mid_over_R", d.depth_mid_over_R},
                      {"percent_change", d.percent},
                      {"mean_percent_change", d.mean_percent}};
  if (d.reaches_floor)
    j["z_SD_over_R"] = "n/a", j["z_SD_note"] = "dilation beyond 1 % reaches the floor";
  else
    j["z_SD_over_R"] = d.z_sd_over_R;
  return j;
}

namespace {

struct Marker {
  std::int64_t id;
  std::int32_t column;
  double top;
};

}  // namespace

SurfaceMarkers pick_surface_markers(const ParticleStore& s, const SensorGeometry& g, Communicator& comm,
                                    int per_column) {
  std::vector<std::vector<Marker>> by_column(static_cast<std::size_t>(g.columns()));
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (s.frozen(i)) continue;
    const double x = s.x[i][0];
    if (x < g.x_edge(0) || x >= g.x_edge(g.columns())) continue;
    const int c = std::min(g.columns() - 1, static_cast<int>((x - g.x_edge(0)) / g.pitch()));
    by_column[c].push_back({s.id[i], c, s.x[i][2] + s.radius[i]});
  }
  std::vector<Marker> mine;
  for (auto& col : by_column) {
    std::sort(col.begin(), col.end(),
              [](const Marker& a, const Marker& b) { return a.top != b.top ? a.top > b.top : a.id < b.id; });
    if (static_cast<int>(col.size()) > per_column) col.resize(static_cast<std::size_t>(per_column));
    mine.insert(mine.end(), col.begin(), col.end());
  }
  // Columns cut by a slab face sent candidates from both sides: pick again over the union (rank 0).
  std::vector<Marker> all = comm.gather(mine);
  std::sort(all.begin(), all.end(), [](const Marker& a, const Marker& b) {
    if (a.column != b.column) return a.column < b.column;
    return a.top != b.top ? a.top > b.top : a.id < b.id;
  });
  SurfaceMarkers m;
  int taken = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    taken = (k > 0 && all[k].column == all[k - 1].column) ? taken + 1 : 0;
    if (taken >= per_column) continue;
    m.id.push_back(all[k].id), m.column.push_back(all[k].column), m.top.push_back(all[k].top);
  }
  return m;
}

nlohmann::json to_json(const SurfaceMarkers& m) {
  return {{"id", m.id}, {"column", m.column}, {"top", m.top}};
}

SurfaceMarkers surface_markers_from_json(const nlohmann::json& j) {
  return {j.at("id").get<std::vector<std::int64_t>>(), j.at("column").get<std::vector<std::int32_t>>(),
          j.at("top").get<std::vector<double>>()};
}

std::vector<double> marker_tops_now(const ParticleStore& s, const SurfaceMarkers& m, Communicator& comm) {
  // Every rank needs the ids: rank 0 holds them; the others learn them from a max-reduced copy.
  std::vector<double> ids(static_cast<std::size_t>(comm.max_all(static_cast<double>(m.id.size()))), 0.0);
  for (std::size_t k = 0; k < m.id.size(); ++k) ids[k] = static_cast<double>(m.id[k]);
  comm.max(ids);
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t k = 0; k < ids.size(); ++k) index[static_cast<std::int64_t>(ids[k])] = k;
  std::vector<double> tops(ids.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (auto it = index.find(s.id[i]); it != index.end()) tops[it->second] = s.x[i][2] + s.radius[i];
  comm.max(tops);
  return tops;
}

namespace {

// Mean after dropping the values beyond 2 standard deviations (the authors' outlier rule), NaN when empty.
double robust_mean(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  auto mean_sd = [](const std::vector<double>& a, double& m, double& sd) {
    m = 0, sd = 0;
    for (double x : a) m += x;
    m /= static_cast<double>(a.size());
    for (double x : a) sd += (x - m) * (x - m);
    sd = a.size() > 1 ? std::sqrt(sd / static_cast<double>(a.size() - 1)) : 0.0;
  };
  double m, sd;
  mean_sd(v, m, sd);
  std::erase_if(v, [&](double x) { return std::abs(x - m) > 2.0 * sd; });
  if (v.empty()) return m;
  mean_sd(v, m, sd);
  return m;
}

}  // namespace

nlohmann::json height_change(const SurfaceMarkers& m, std::span<const double> tops_now, int columns,
                             int c_begin, int c_end, double base_radius) {
  // Per marker its rise; a grain thrown far or lost is an outlier of its column, not a height change.
  std::vector<std::vector<double>> rise(static_cast<std::size_t>(columns));
  for (std::size_t k = 0; k < m.id.size() && k < tops_now.size(); ++k)
    if (std::isfinite(tops_now[k])) rise[m.column[k]].push_back(tops_now[k] - m.top[k]);
  nlohmann::json per = nlohmann::json::array();
  std::vector<double> region;
  for (int c = 0; c < columns; ++c) {
    const double dz = robust_mean(rise[c]) / base_radius * 100.0;
    per.push_back(std::isfinite(dz) ? nlohmann::json(dz) : nlohmann::json());
    if (c >= c_begin && c < c_end && std::isfinite(dz)) region.push_back(dz);
  }
  double mean = 0, sd = 0;
  for (double x : region) mean += x;
  if (!region.empty()) mean /= static_cast<double>(region.size());
  for (double x : region) sd += (x - mean) * (x - mean);
  if (region.size() > 1) sd = std::sqrt(sd / static_cast<double>(region.size() - 1));
  return {{"dz_percent_of_R", {{"mean", mean}, {"sd", sd}, {"n", region.size()}}},
          {"per_column_percent_of_R", per},
          {"markers", m.id.size()}};
}

}  // namespace sid
