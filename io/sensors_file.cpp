#include "io/sensors_file.h"

#include <hdf5.h>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <vector>

#include "io/sensors_xdmf.h"

namespace sid {

namespace {

void need(herr_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("sensors.h5: cannot write " + what);
}

hid_t need_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("sensors.h5: cannot create " + what);
  return id;
}

void text_attr(hid_t obj, const char* name, const std::string& value) {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, value.size() + 1);
  const hid_t sp = H5Screate(H5S_SCALAR);
  const hid_t a = need_id(H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT), name);
  need(H5Awrite(a, t, value.c_str()), name);
  H5Aclose(a), H5Sclose(sp), H5Tclose(t);
}

void number_attr(hid_t obj, const char* name, double v) {
  const hid_t sp = H5Screate(H5S_SCALAR);
  const hid_t a = need_id(H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT), name);
  need(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), name);
  H5Aclose(a), H5Sclose(sp);
}

// A dataset of `dims` doubles with its unit (H5MD style: a `unit` attribute).
void dataset(hid_t group, const char* name, const std::vector<double>& v, std::vector<hsize_t> dims,
             const char* unit) {
  const hid_t sp = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t d =
      need_id(H5Dcreate2(group, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name);
  need(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), name);
  text_attr(d, "unit", unit);
  H5Dclose(d), H5Sclose(sp);
}

// The sensor cells as a mesh for the XDMF sidecar: corner points (x, 0, z), index c (rows + 1) + r, and one
// quadrilateral per sensor in [column][row] order.
void write_mesh(hid_t f, const std::vector<double>& xe, const std::vector<double>& ze) {
  const hid_t m = need_id(H5Gcreate2(f, "xdmf", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "xdmf");
  std::vector<double> pts;
  for (double x : xe)
    for (double z : ze) pts.insert(pts.end(), {x, 0.0, z});
  dataset(m, "points", pts, {pts.size() / 3, 3}, "m");
  const hsize_t cols = xe.size() - 1, rows = ze.size() - 1, stride = ze.size();
  std::vector<long long> quads;
  for (hsize_t c = 0; c < cols; ++c)
    for (hsize_t r = 0; r < rows; ++r) {
      const long long a = static_cast<long long>(c * stride + r), b = a + static_cast<long long>(stride);
      quads.insert(quads.end(), {a, b, b + 1, a + 1});
    }
  const hsize_t qd[2] = {cols * rows, 4};
  const hid_t sp = H5Screate_simple(2, qd, nullptr);
  const hid_t d =
      need_id(H5Dcreate2(m, "quads", H5T_NATIVE_LLONG, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "quads");
  need(H5Dwrite(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, quads.data()), "quads");
  H5Dclose(d), H5Sclose(sp), H5Gclose(m);
}

}  // namespace

void write_sensors_file(const std::string& path, const SensorRecord& sensors, double v0) {
  const SensorGeometry& g = sensors.geometry();
  const std::vector<SensorDetector>& det = sensors.detectors();
  const std::string tmp = path + ".tmp";
  const hid_t f = need_id(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), tmp);
  text_attr(f, "format", "sid-sensors");
  number_attr(f, "format_version", 1);
  text_attr(f, "frame", "x along the channel from the piston wall, y across (periodic), z up");
  number_attr(f, "piston_speed_m_per_s", v0);
  number_attr(f, "base_radius_m", sensors.base_radius());  // R of the first species: the _over_R unit
  number_attr(f, "sample_every_steps", static_cast<double>(sensors.every()));
  const hid_t grid = need_id(H5Gcreate2(f, "grid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "grid");
  std::vector<double> xe, ze;
  for (int c = 0; c <= g.columns(); ++c) xe.push_back(g.x_edge(c));
  for (int r = 0; r <= g.rows(); ++r) ze.push_back(g.z_edge(r));
  dataset(grid, "x_edges", xe, {xe.size()}, "m");
  dataset(grid, "z_edges", ze, {ze.size()}, "m");  // from the grain line down to the floor
  number_attr(grid, "grain_line_m", g.grain_line());
  H5Gclose(grid);
  // Per sensor: [column][row] arrays, -1 where a detector saw nothing.
  const hid_t s = need_id(H5Gcreate2(f, "sensors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "sensors");
  const std::vector<hsize_t> dims = {static_cast<hsize_t>(g.columns()), static_cast<hsize_t>(g.rows())};
  std::vector<std::string> names;
  auto field = [&](const char* name, const char* unit,
                   const std::function<double(const SensorDetector&)>& get) {
    names.push_back(name);
    std::vector<double> v;
    for (const SensorDetector& d : det) v.push_back(get(d));
    dataset(s, name, v, dims, unit);
  };
  field("arrival_time", "s", [](const SensorDetector& d) { return d.arrival_time; });
  field("peak_time", "s", [](const SensorDetector& d) { return d.peak_time; });
  field("peak_force", "N", [](const SensorDetector& d) { return d.peak_force; });
  field("filtered_peak_time", "s", [](const SensorDetector& d) { return d.filtered_time; });
  field("filtered_peak_force", "N", [](const SensorDetector& d) { return d.filtered_force; });
  field("delta_0", "m", [](const SensorDetector& d) { return d.delta_0; });
  field("delta_m", "m", [](const SensorDetector& d) { return d.delta_m; });
  field("delta_m_time", "s", [](const SensorDetector& d) { return d.delta_m_time; });
  field("v_m", "m s-1", [](const SensorDetector& d) { return d.v_m; });
  field("v_m_time", "s", [](const SensorDetector& d) { return d.v_m_time; });
  field("f_max", "N", [](const SensorDetector& d) { return d.f_max; });
  field("f_max_time", "s", [](const SensorDetector& d) { return d.f_max_time; });
  field("samples", "1", [](const SensorDetector& d) { return static_cast<double>(d.samples); });
  H5Gclose(s);
  write_mesh(f, xe, ze);
  // The decimated time series: /series/column_<c> [sample][row][field], fields in the `fields` attribute.
  if (!sensors.series_columns().empty()) {
    const hid_t ts = need_id(H5Gcreate2(f, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "series");
    std::string fields;
    for (const char* name : SensorRecord::kSeriesFields) {
      if (!fields.empty()) fields += ' ';
      fields += name;
    }
    text_attr(ts, "fields", fields);
    for (std::size_t k = 0; k < sensors.series_columns().size(); ++k) {
      const int c = sensors.series_columns()[k];
      const std::vector<double>& v = sensors.series()[k];
      const hsize_t per = static_cast<hsize_t>(g.rows()) * SensorRecord::kSeriesWidth;
      const std::string name = "column_" + std::to_string(c);
      dataset(ts, name.c_str(), v,
              {per ? v.size() / per : 0, static_cast<hsize_t>(g.rows()), SensorRecord::kSeriesWidth},
              "see fields");
      const hid_t d = H5Dopen2(ts, name.c_str(), H5P_DEFAULT);
      number_attr(d, "x_lo_m", g.x_edge(c));
      number_attr(d, "x_hi_m", g.x_edge(c + 1));
      H5Dclose(d);
    }
    H5Gclose(ts);
  }
  need(H5Fclose(f), tmp);
  std::filesystem::rename(tmp, path);  // a reader never sees half a file
  const std::filesystem::path p(path);
  write_sensors_xdmf(std::filesystem::path(p).replace_extension(".xdmf2").string(), p.filename().string(),
                     g.columns(), g.rows(), names);
}

}  // namespace sid
