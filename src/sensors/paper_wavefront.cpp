#include "sensors/paper_wavefront.h"

#include <algorithm>

namespace sid {

namespace {

constexpr int kFloorRowsLeftOut =
    3;  // the script's rows 1 .. Z-3 from the surface ("stop ... before the wall")

}  // namespace

PaperWavefront paper_wavefront(const SensorRecord& rec, int depth_rows) {
  const SensorGeometry& g = rec.geometry();
  PaperWavefront p;
  p.depth_rows = depth_rows > 0 ? depth_rows : g.rows();
  const int Z = p.depth_rows;
  std::vector<double> f, dm, vm;
  double f_sum = 0, dm_sum = 0, vm_sum = 0;
  // 1-based columns 3 .. Z-2 are 0-based 2 .. Z-3; rows from the grain line down (sid's row 0, as the
  // script).
  for (int c = 2; c <= Z - 3 && c < g.columns(); ++c) {
    double fs = 0, ds = 0, vs = 0;
    int n = 0;
    for (int r = 0; r < g.rows() - kFloorRowsLeftOut; ++r) {
      const SensorDetector& d = rec.at(c, r);
      if (d.samples == 0 || d.f_max <= 0) continue;  // an empty bin: NaN in the script, left out by nanmean
      fs += d.f_max, ds += d.delta_m, vs += d.v_m, ++n;
    }
    if (n == 0) continue;
    f.push_back(fs / n), dm.push_back(ds / n), vm.push_back(vs / n);
    f_sum += f.back(), dm_sum += dm.back(), vm_sum += vm.back();
    if (p.first_column < 0) p.first_column = c;
    p.last_column = c;
  }
  if (Z > 0) p.F_m = f_sum / Z, p.delta_m = dm_sum / Z, p.v_m = vm_sum / Z;
  p.F_columns = spread_of(f), p.delta_m_columns = spread_of(dm), p.v_m_columns = spread_of(vm);
  if (p.first_column >= 0) {
    p.x_from_R = (rec.column_centre(p.first_column) - g.x_edge(0)) / rec.base_radius();
    p.x_to_R = (rec.column_centre(p.last_column) - g.x_edge(0)) / rec.base_radius();
  }
  return p;
}

nlohmann::json to_json(const PaperWavefront& p) {
  if (!p.ok())
    return {{"depth_rows", p.depth_rows}, {"none_reason", "no sensor of the rule's columns saw a force"}};
  return {{"depth_rows", p.depth_rows},
          {"columns", {p.first_column, p.last_column + 1}},
          {"x_over_R", {p.x_from_R, p.x_to_R}},
          {"F_m_N", p.F_m},
          {"delta_m_m", p.delta_m},
          {"v_m_m_per_s", p.v_m},
          {"F_m_columns_N", to_json(p.F_columns)},
          {"delta_m_columns_m", to_json(p.delta_m_columns)},
          {"v_m_columns_m_per_s", to_json(p.v_m_columns)}};
}

}  // namespace sid
