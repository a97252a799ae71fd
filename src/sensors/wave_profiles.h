#pragma once
// What the paper reads off the sensor grid once the wave has passed (MEASUREMENTS.md 3-4): the wavefront
// values against depth and over the measurement region, the blast-loading profile delta_m/delta_0 (x) with
// the end of the blast-loading zone, and the wavefront angle from the arrival-time field. Pure functions of
// a SensorRecord.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensors/sensor_record.h"

namespace sid {

// The measurement region: the columns whose centre lies in the middle half of the channel ("roughly half
// the channel, with the midpoint located at the center of the channel").
struct ColumnRange {
  int begin = 0, end = 0;  // [begin, end)
};
ColumnRange measurement_region(const SensorRecord& rec);
ColumnRange measurement_region(const SensorGeometry& g);

// Mean and sample spread of the values that were seen (the paper's error bars are spreads).
struct Spread {
  double mean = 0, sd = 0;
  int n = 0;
};
Spread spread_of(const std::vector<double>& v);

// Per depth row, over the region's columns: the authors' peak force F_m, the filtered one, delta_m,
// delta_0, v_m; and the same over every sensor of the region.
struct DepthProfile {
  struct Row {
    double depth_over_R = 0;  // the row's middle below the grain line
    Spread peak_force, filtered_force, delta_m, delta_0, v_m;
  };
  std::vector<Row> rows;
  Spread peak_force, filtered_force, delta_m, delta_0, v_m, ratio;  // over the region (ratio = dm / d0)
  double disagreeing_fraction = 0;  // sensors where the authors' and the filtered picks differ by > 2 samples
};
DepthProfile depth_profile(const SensorRecord& rec);

// delta_m / delta_0 per column averaged over the rows with delta_0 > 0, and the end of the blast-loading
// zone: "the first post-peak occurrence of delta_m/delta_0 falling within three deviations of the DSW
// wavefront mean" (the mean and deviation over the measurement region).
struct BlastLoading {
  std::vector<double> x_over_R, ratio;  // per column centre, from x_lo; ratio < 0 where no row had delta_0
  Spread dsw;                           // over the region's columns
  double peak_x_over_R = -1, peak_ratio = 0;
  double end_x_over_R = -1;  // -1: none
  std::string none_reason;   // why there is no end (empty when there is one)
};
BlastLoading blast_loading(const SensorRecord& rec);

// The wavefront angle theta between the lateral direction and the front normal, from a plane fit of the
// region's arrival times t = a + x / c + s depth (depth below the grain line): tan theta = -c s, positive
// when the front reaches depth before the surface (the front normal points up). Per row from the row-mean
// delays (degrees).
struct WavefrontAngle {
  double theta_deg = 0, speed = 0;  // overall; speed = the fit's c
  int points = 0;
  std::vector<double> row_theta_deg;  // between row r and r + 1 (size rows - 1), NaN where unknown
  bool ok() const { return points >= 6 && speed > 0; }
};
WavefrontAngle wavefront_angle(const SensorRecord& rec);

nlohmann::json to_json(const Spread& s);
nlohmann::json to_json(const DepthProfile& p);
nlohmann::json to_json(const BlastLoading& b);
nlohmann::json to_json(const WavefrontAngle& a);

}  // namespace sid
