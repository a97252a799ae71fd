#pragma once
// What a [sensors] table sets (docs/measurements.md): the grid, its sampling and the wave detectors.
#include <cstdint>
#include <vector>

namespace sid {

enum class SensorMembership {
  kWhole,   // the authors': the grain lies wholly inside (centre at least r from the column and row edges)
  kCentre,  // the grain's centre lies inside
};

struct DetectorSettings {
  double peak_threshold = 100;  // the authors': (peak - F0) / F0 above this (100 at v0 = 10 m/s, else 10)
  int baseline_samples = 3;     // F0: mean of the first samples of |mean F_x|
  int smoothing = 5;            // filtered detector: centred moving average over this many samples (odd)
  double prominence = 0.5;  // filtered detector: first smoothed maximum above this fraction of the largest
  double arrival_force = 1e-7;  // the authors' arrival: mean |F| above this (N), or 100 x its start value
  int paper_every = 1;  // the paper-cadence maxima take every n-th sample (the authors' output interval)
};

struct SensorSettings {
  double pitch = 0;                                  // m; 0 = 4 R (the authors' 5 mm at R = 1.25 mm)
  SensorMembership rule = SensorMembership::kWhole;  // the authors' rule
  std::uint64_t every = 0;                           // steps between samples; 0 = from the physics
  DetectorSettings detect;
  double cw_range[2] = {6, 46};    // column centres (x - x_lo) / R of the c_w fit (the authors' bins 2..12)
  double cp_range[2] = {78, 158};  // ... of the c_p fit (bins 20..40)
  std::vector<double> series_x_R;  // columns (x / R from x_lo) whose every row keeps a time series
  int series_every = 1;            // ... of every n-th sample (decimation)
  // The authors' output interval (s) for the paper-cadence maxima; 0 = half the time the wave takes to cross
  // one sensor, pitch / (2 max(v0, c0)): their 250 steps of 1e-6 s at 10 m/s on 5 mm sensors.
  double paper_interval_s = 0;
};

// The sensor size: the given pitch, or 4 R of the base grain (the authors' 5 mm at R = 1.25 mm).
inline double sensor_pitch(const SensorSettings& s, double base_radius) {
  return s.pitch > 0 ? s.pitch : 4.0 * base_radius;
}

// The authors' output interval: the given one, or half the time the wave (at wave_speed) takes to cross a
// sensor.
inline double paper_output_interval(const SensorSettings& s, double pitch, double wave_speed) {
  return s.paper_interval_s > 0 ? s.paper_interval_s : pitch / (2.0 * wave_speed);
}

}  // namespace sid
