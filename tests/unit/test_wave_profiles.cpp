// The wave's profiles (issue 11) on synthetic detector fields with a known answer: a blast-loading zone of
// known end, a flat profile (no zone), an outburst inside the region, a tilted plane front of known angle,
// and the region means against the values planted in the middle half only.
#include <gtest/gtest.h>

#include <cmath>

#include "sensors/wave_profiles.h"

using namespace sid;

namespace {

constexpr double R = 1.25e-3;

// A 200 R channel of 4 R columns, 5 rows below a grain line at 20 R; `fill(c, r, d)` sets each detector.
template <class Fill>
SensorRecord record_with(Fill fill) {
  const SensorGeometry g(0.0, 200 * R, 0.0, 20 * R, 4 * R);
  SensorRecord rec(g, SensorSettings{}, R, 10, 1e-5);
  nlohmann::json state = nlohmann::json::array();
  for (int c = 0; c < g.columns(); ++c)
    for (int r = 0; r < g.rows(); ++r) {
      SensorDetector d;
      d.samples = 100;
      d.delta_0 = 1e-6;
      d.delta_m = 1e-6;
      fill(c, r, d);
      state.push_back(d.to_json());
    }
  rec.restore(state);
  return rec;
}

double centre_over_R(int c) {
  return 4.0 * c + 2.0;
}

}  // namespace

TEST(BlastLoading, EndIsTheFirstColumnBackInsideTheDswBand) {
  // delta_m/delta_0 = 20 near the piston, decaying to 1 +- 0.02 (alternating) from x = 40 R on.
  const SensorRecord rec = record_with([](int c, int, SensorDetector& d) {
    const double x = centre_over_R(c);
    const double ratio = x < 40 ? 20.0 - 0.45 * x : 1.0 + ((c % 2) ? 0.02 : -0.02);
    d.delta_m = ratio * d.delta_0;
  });
  const BlastLoading b = blast_loading(rec);
  EXPECT_NEAR(b.dsw.mean, 1.0, 0.005);
  EXPECT_NEAR(b.dsw.sd, 0.02, 0.002);
  EXPECT_NEAR(b.peak_x_over_R, 2.0, 1e-9);
  EXPECT_NEAR(b.end_x_over_R, 42.0, 1e-9);  // the first centre beyond 40 R
  EXPECT_TRUE(b.none_reason.empty());
}

TEST(BlastLoading, FlatProfileHasNoZoneAndSaysWhy) {
  const SensorRecord rec =
      record_with([](int c, int, SensorDetector& d) { d.delta_m = (1.0 + 0.05 * std::sin(c)) * d.delta_0; });
  const BlastLoading b = blast_loading(rec);
  EXPECT_LT(b.end_x_over_R, 0);
  EXPECT_NE(b.none_reason.find("no blast-loading zone"), std::string::npos);
}

TEST(BlastLoading, OutburstInsideTheRegionIsNotABlastZone) {
  const SensorRecord rec = record_with(
      [](int c, int, SensorDetector& d) { d.delta_m = (c == 25 ? 30.0 : 1.0 + 0.01 * (c % 3)) * d.delta_0; });
  const BlastLoading b = blast_loading(rec);
  EXPECT_LT(b.end_x_over_R, 0);
  EXPECT_NE(b.none_reason.find("inside the measurement region"), std::string::npos);
}

TEST(WavefrontAngle, PlaneFrontOfKnownTiltIsRecovered) {
  // t = x / c - depth tan(theta) / c: the deep rows are reached first, the front normal points up.
  const double c = 12.0, theta = 5.0 * M_PI / 180.0;
  const SensorRecord rec = record_with([&](int col, int r, SensorDetector& d) {
    const double x = centre_over_R(col) * R;
    const double depth = (2.0 + 4.0 * r) * R;  // row middles below the grain line (last row: 18 R)
    d.arrival_time = x / c - depth * std::tan(theta) / c + 1e-4;
  });
  const WavefrontAngle a = wavefront_angle(rec);
  ASSERT_TRUE(a.ok());
  EXPECT_NEAR(a.speed, c, 1e-9 * c);
  EXPECT_NEAR(a.theta_deg, 5.0, 1e-9);
  for (double t : a.row_theta_deg) EXPECT_NEAR(t, 5.0, 1e-9);
}

TEST(DepthProfile, RegionMeansUseTheMiddleHalfOnly) {
  // Peak force 1e-3 N (row 0) and 2e-3 N (rows below) in the middle half, 1 N elsewhere.
  const SensorRecord rec = record_with([](int c, int r, SensorDetector& d) {
    const double x = centre_over_R(c);
    const bool inside = x >= 50 && x <= 150;
    d.peak_time = 1e-3;
    d.peak_force = inside ? (r == 0 ? 1e-3 : 2e-3) : 1.0;
    d.filtered_time = r == 0 ? 1e-3 : 2e-3;  // rows below: the filtered pick 1 ms later (> 2 samples)
    d.filtered_force = d.peak_force;
    d.v_m = inside ? 0.5 : 9.0;
  });
  const ColumnRange reg = measurement_region(rec);
  EXPECT_EQ(reg.begin, 12);  // centre 50 R
  EXPECT_EQ(reg.end, 38);    // last centre 150 R
  const DepthProfile p = depth_profile(rec);
  ASSERT_EQ(p.rows.size(), 5u);
  EXPECT_DOUBLE_EQ(p.rows[0].peak_force.mean, 1e-3);
  EXPECT_DOUBLE_EQ(p.rows[3].peak_force.mean, 2e-3);
  EXPECT_EQ(p.rows[0].peak_force.n, 26);
  EXPECT_NEAR(p.peak_force.mean, (1e-3 + 4 * 2e-3) / 5, 1e-15);
  EXPECT_DOUBLE_EQ(p.v_m.mean, 0.5);
  EXPECT_DOUBLE_EQ(p.disagreeing_fraction, 0.8);
  EXPECT_DOUBLE_EQ(p.rows[0].depth_over_R, 2.0);
}
