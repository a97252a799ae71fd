#include "sensors/wave_detectors.h"

#include <algorithm>
#include <cmath>

namespace sid {

void SensorDetector::add(double t, const SensorSample& s, const DetectorSettings& set) {
  const double lat = std::abs(s.force[0]);  // lateral = along the channel: sid's x (the authors' y)
  const double speed = s.velocity.norm();
  if (samples == 0) {
    f0_abs_ = s.force_abs;
    delta_0 = s.overlap;
  }
  ++samples;
  if (samples <= set.baseline_samples) {
    base_sum_ += lat;
    f0_lat_ = base_sum_ / samples;
  }
  // Arrival: the authors' absolute level, or 100 x the start value when the sensor is loaded at rest.
  const double level = f0_abs_ > set.arrival_force ? 100.0 * f0_abs_ : set.arrival_force;
  if (arrival_time < 0 && s.force_abs > level) arrival_time = t;
  if (s.overlap > delta_m) delta_m = s.overlap, delta_m_time = t;
  if (speed > v_m) v_m = speed, v_m_time = t;
  if (s.force_abs > f_max) f_max = s.force_abs, f_max_time = t;
  if ((samples - 1) % std::max(1, set.paper_every) == 0) {
    f_max_paper = std::max(f_max_paper, s.force_abs);
    delta_m_paper = std::max(delta_m_paper, s.overlap);
    v_m_paper = std::max(v_m_paper, speed);
  }
  // The authors' detector (MATLAB findpeaks, no options): the first sample above both neighbours whose rise
  // over the baseline exceeds the threshold.
  if (samples >= 3 && peak_time < 0 && prev_[1] > prev_[0] && prev_[1] > lat && f0_lat_ > 0 &&
      (prev_[1] - f0_lat_) / f0_lat_ > set.peak_threshold) {
    peak_time = prev_t_[1];
    peak_force = prev_[1];
  }
  prev_[0] = prev_[1], prev_t_[0] = prev_t_[1];
  prev_[1] = lat, prev_t_[1] = t;
  // The filtered detector: a centred moving average, its local maxima kept while they may be the first one
  // above `prominence` x the largest (a later, larger maximum can only raise the bar).
  window_.push_back(lat);
  window_t_.push_back(t);
  const std::size_t w = static_cast<std::size_t>(std::max(1, set.smoothing));
  if (window_.size() > w) window_.erase(window_.begin()), window_t_.erase(window_t_.begin());
  if (window_.size() < w) return;
  double mean = 0;
  for (double v : window_) mean += v;
  mean /= static_cast<double>(w);
  const double tc = window_t_[w / 2];
  if (smooth_n_ >= 2 && smooth_prev_[1] > smooth_prev_[0] && smooth_prev_[1] > mean) {
    const double value = smooth_prev_[1];
    smooth_max_ = std::max(smooth_max_, value);
    maxima_.push_back({smooth_t_[1], value});
    std::erase_if(maxima_, [&](const auto& m) { return m[1] < set.prominence * smooth_max_; });
  }
  smooth_prev_[0] = smooth_prev_[1], smooth_t_[0] = smooth_t_[1];
  smooth_prev_[1] = mean, smooth_t_[1] = tc;
  ++smooth_n_;
}

void SensorDetector::finish(const DetectorSettings& set) {
  // The first kept maximum whose rise over the baseline also passes the authors' threshold.
  for (const auto& m : maxima_)
    if (m[1] >= set.prominence * smooth_max_ && f0_lat_ > 0 &&
        (m[1] - f0_lat_) / f0_lat_ > set.peak_threshold) {
      filtered_time = m[0];
      filtered_force = m[1];
      return;
    }
}

nlohmann::json SensorDetector::to_json() const {
  return nlohmann::json::array(
      {arrival_time,  peak_time,    peak_force, filtered_time, filtered_force,  delta_0,
       delta_m,       delta_m_time, v_m,        v_m_time,      f_max,           f_max_time,
       samples,       f0_abs_,      f0_lat_,    base_sum_,     prev_[0],        prev_[1],
       prev_t_[0],    prev_t_[1],   window_,    window_t_,     smooth_prev_[0], smooth_prev_[1],
       smooth_t_[0],  smooth_t_[1], smooth_n_,  smooth_max_,   maxima_,         f_max_paper,
       delta_m_paper, v_m_paper});
}

SensorDetector SensorDetector::from_json(const nlohmann::json& j) {
  SensorDetector d;
  std::size_t k = 0;
  auto next = [&]() -> const nlohmann::json& { return j.at(k++); };
  for (double* v : {&d.arrival_time, &d.peak_time, &d.peak_force, &d.filtered_time, &d.filtered_force,
                    &d.delta_0, &d.delta_m, &d.delta_m_time, &d.v_m, &d.v_m_time, &d.f_max, &d.f_max_time})
    *v = next().get<double>();
  d.samples = next().get<int>();
  for (double* v :
       {&d.f0_abs_, &d.f0_lat_, &d.base_sum_, &d.prev_[0], &d.prev_[1], &d.prev_t_[0], &d.prev_t_[1]})
    *v = next().get<double>();
  d.window_ = next().get<std::vector<double>>();
  d.window_t_ = next().get<std::vector<double>>();
  for (double* v : {&d.smooth_prev_[0], &d.smooth_prev_[1], &d.smooth_t_[0], &d.smooth_t_[1]})
    *v = next().get<double>();
  d.smooth_n_ = next().get<int>();
  d.smooth_max_ = next().get<double>();
  d.maxima_ = next().get<std::vector<std::array<double, 2>>>();
  if (k + 3 <= j.size()) {
    for (double* v : {&d.f_max_paper, &d.delta_m_paper, &d.v_m_paper}) *v = next().get<double>();
  } else {  // a checkpoint of an earlier version: its maxima at every sample stand in for them
    d.f_max_paper = d.f_max, d.delta_m_paper = d.delta_m, d.v_m_paper = d.v_m;
  }
  return d;
}

}  // namespace sid
