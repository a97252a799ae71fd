#pragma once
// What a sensor grid has recorded of a wave: the grid, the per-sensor detectors fed one sample of every
// sensor at a time, and the results computed from them (speed fits, profiles). No communication and no
// Simulation: the in-situ reducer feeds it on rank 0, `sid measure` feeds it from a series of dumps.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "sensors/sensor_grid.h"
#include "sensors/sensor_settings.h"
#include "sensors/wave_detectors.h"
#include "sensors/wave_fits.h"

namespace sid {

class SensorRecord {
 public:
  SensorRecord() = default;
  // interval_s: the time between samples (every x dt).
  SensorRecord(const SensorGeometry& g, const SensorSettings& set, double base_radius, std::uint64_t every,
               double interval_s);
  // One sample of every sensor (index column * rows + row), t in s since the start of the wave.
  void add(double t, const std::vector<SensorSample>& all);
  void finish();  // ends the filtered detectors

  const SensorGeometry& geometry() const { return geo_; }
  const SensorSettings& settings() const { return set_; }
  double base_radius() const { return base_r_; }
  std::uint64_t every() const { return every_; }
  double sample_interval() const { return interval_; }
  const std::vector<SensorDetector>& detectors() const { return det_; }
  const SensorDetector& at(int column, int row) const { return det_[column * geo_.rows() + row]; }
  double column_centre(int c) const { return 0.5 * (geo_.x_edge(c) + geo_.x_edge(c + 1)); }
  // Farthest column centre (m) where some row has seen the wave arrive (x_lo before any).
  double front_x() const;
  // A row's speed fit over column centres in range (R from x_lo), on peak or arrival times.
  SpeedFit row_fit(int row, const double range[2], bool arrival) const;
  // Everything the grid says about the wave: per-row speed fits, the measurement region's profiles, the
  // blast-loading zone, the wavefront angle (sensors/wave_profiles.h).
  nlohmann::json results() const;
  // The current c_p estimate: the mean over rows of the fits so far (0 before 3 columns have peaked).
  double c_p_now() const;

  // The decimated time series of the chosen columns ([sensors] series_x_R): per column, per kept sample,
  // per row the values of kSeriesFields.
  static constexpr const char* kSeriesFields[] = {
      "t_s",         "count",     "force_abs_N",     "force_x_N",       "force_z_N",       "v_x_m_per_s",
      "v_z_m_per_s", "overlap_m", "stress_xx_Pa_m3", "stress_zz_Pa_m3", "stress_xz_Pa_m3", "coordination"};
  static constexpr int kSeriesWidth = 12;
  const std::vector<int>& series_columns() const { return series_cols_; }
  const std::vector<std::vector<double>>& series() const { return series_; }  // [column][sample][row][field]

  nlohmann::json state() const;  // the detectors, for a stop checkpoint
  void restore(const nlohmann::json& j);
  nlohmann::json series_state() const { return series_; }
  void restore_series(const nlohmann::json& j);

 private:
  nlohmann::json region_json() const;
  nlohmann::json paper_wavefront_json() const;

  SensorGeometry geo_;
  SensorSettings set_;
  double base_r_ = 0;
  std::uint64_t every_ = 1;
  double interval_ = 0;
  std::vector<SensorDetector> det_;
  std::vector<int> series_cols_;
  std::vector<std::vector<double>> series_;
  int added_ = 0;  // samples seen (the decimation counter; restored with the detectors' sample count)
};

}  // namespace sid
