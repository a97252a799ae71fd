#pragma once
// Per-sensor running detectors of the passing wave (MEASUREMENTS.md 3): fed one sample at a time, they keep
// no time series. Arrival; the authors' first-peak-above-threshold detector on |mean F_x|; a filtered
// wavefront detector (the paper's future work); delta_0, delta_m, v_m and max |F| with their times.
#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "sensors/sensor_grid.h"

namespace sid {

struct SensorDetector {
  // Results (times in s; -1 = not seen).
  double arrival_time = -1;
  double peak_time = -1, peak_force = 0;  // the authors' detector: first qualifying local max of |F_x|
  double filtered_time = -1, filtered_force = 0;  // the filtered detector
  double delta_0 = 0, delta_m = 0, delta_m_time = -1;
  double v_m = 0, v_m_time = -1;
  double f_max = 0, f_max_time = -1;  // max mean |F|
  // The same maxima over the samples at the authors' output interval only (every paper_every-th sample from
  // the first): what their dumps every 250 steps could see (sensors/paper_wavefront.h).
  double f_max_paper = 0, delta_m_paper = 0, v_m_paper = 0;
  int samples = 0;

  void add(double t, const SensorSample& s, const DetectorSettings& set);
  // Ends the filtered detector (its pick needs the largest smoothed peak).
  void finish(const DetectorSettings& set);
  // Everything, for a stop checkpoint (doubles round-trip exactly through JSON).
  nlohmann::json to_json() const;
  static SensorDetector from_json(const nlohmann::json& j);

 private:
  double f0_abs_ = 0, f0_lat_ = 0, base_sum_ = 0;
  double prev_[2] = {0, 0}, prev_t_[2] = {0, 0};  // the last two |F_x| samples (local-maximum test)
  std::vector<double> window_, window_t_;         // the last `smoothing` raw samples
  double smooth_prev_[2] = {0, 0}, smooth_t_[2] = {0, 0};
  int smooth_n_ = 0;
  double smooth_max_ = 0;
  std::vector<std::array<double, 2>> maxima_;  // smoothed local maxima (t, value) that may still be the pick
};

}  // namespace sid
