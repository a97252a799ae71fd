// Dilation pieces (issue 11) against hand-computed answers: depth bins of planted cells, %drho and z_SD of
// known profiles (a surface layer, a whole-channel lift, a compaction), the marker pick per column, and the
// height change with one outlier marker dropped by the 2-sigma rule.
#include <gtest/gtest.h>

#include <cmath>

#include "sensors/dilation.h"

using namespace sid;

namespace {

constexpr double R = 1e-3;

DepthPacking profile(std::vector<double> phi) {
  DepthPacking p;
  p.surface = 4 * R * static_cast<double>(phi.size());
  p.floor = 0;
  p.bin = 4 * R;
  for (std::size_t b = 0; b < phi.size(); ++b) p.depth_top.push_back(b * p.bin), p.count.push_back(100);
  p.phi = std::move(phi);
  return p;
}

}  // namespace

TEST(DepthPacking, BinsSumSphereAndCellVolumesByDepthBelowTheSurface) {
  ParticleStore s;
  // Three grains at depths 1, 5 and 6 mm below a 20 mm surface, one outside the x range, one frozen.
  const double zs[] = {0.019, 0.015, 0.014, 0.015, 0.015};
  const double xs[] = {0.5, 0.5, 0.5, 2.0, 0.5};
  for (int k = 0; k < 5; ++k)
    s.add_owned(k + 1, 0, R, 1e-5, Vec3(xs[k], 0, zs[k]), Vec3::Zero(), Vec3::Zero());
  s.flags[4] |= kFrozen;
  const std::vector<double> cells = {8e-9, 4e-9, 6e-9, 1.0, 1.0};
  const DepthPackingLayout l = depth_packing_layout(0.02, 0.0, 4 * R, 0.0, 1.0, 1.0);
  ASSERT_EQ(l.bins, 5);
  const std::vector<std::int64_t> sums = depth_packing_sums(s, cells, l);
  const DepthPacking p = finish_depth_packing(sums, l);
  const double vs = 4.0 / 3.0 * M_PI * R * R * R;
  EXPECT_NEAR(p.phi[0], vs / 8e-9, 1e-9);
  EXPECT_NEAR(p.phi[1], 2 * vs / 10e-9, 1e-9);
  EXPECT_EQ(p.count[1], 2);
  EXPECT_EQ(p.count[2], 0);
}

TEST(Dilation, ZsdIsTheBottomOfTheDeepestBinDilatedBeyondOnePercent) {
  // -10 %, -5 %, -0.5 %, -3 %, +0.5 %: the profile last exceeds 1 % in the fourth 4 R bin: z_SD = 16 R.
  const DepthPacking a = profile({0.6, 0.6, 0.6, 0.6, 0.6}), b = profile({0.54, 0.57, 0.597, 0.582, 0.603});
  const DilationProfile d = dilation_profile(a, b, R);
  ASSERT_EQ(d.percent.size(), 5u);
  EXPECT_NEAR(d.percent[0], -10.0, 1e-9);
  EXPECT_NEAR(d.percent[2], -0.5, 1e-9);
  EXPECT_NEAR(d.z_sd_over_R, 16.0, 1e-9);
  EXPECT_FALSE(d.reaches_floor);
  EXPECT_NEAR(d.mean_percent, (0.54 + 0.57 + 0.597 + 0.582 + 0.603 - 3.0) / 3.0 * 100, 1e-9);
  EXPECT_NEAR(d.depth_mid_over_R[1], 6.0, 1e-9);
  // Dilated down to the deepest bin: the dilation reaches the floor, z_SD is not applicable.
  const DilationProfile deep = dilation_profile(profile({0.6, 0.6, 0.6}), profile({0.597, 0.6, 0.58}), R);
  EXPECT_TRUE(deep.reaches_floor);
}

TEST(Dilation, WholeChannelLiftIsNotApplicableAndCompactionIsZero) {
  const DilationProfile lift = dilation_profile(profile({0.6, 0.6, 0.6}), profile({0.5, 0.5, 0.52}), R);
  EXPECT_TRUE(lift.reaches_floor);
  EXPECT_EQ(to_json(lift)["z_SD_over_R"], "n/a");
  const DilationProfile compact = dilation_profile(profile({0.6, 0.6}), profile({0.62, 0.61}), R);
  EXPECT_DOUBLE_EQ(compact.z_sd_over_R, 0.0);
  EXPECT_FALSE(compact.reaches_floor);
  EXPECT_GT(compact.mean_percent, 0.0);
}

TEST(SurfaceMarkers, TopGrainsPerColumnAndTheirHeightChange) {
  const SensorGeometry g(0.0, 0.008, 0.0, 0.01, 4 * R);  // two columns
  ParticleStore s;
  // Column 0: 25 grains at tops 1..25 mm; column 1: 3 grains.
  for (int k = 0; k < 25; ++k)
    s.add_owned(k + 1, 0, R, 1e-5, Vec3(0.002, 0, 1e-3 * (k + 1) - R), Vec3::Zero(), Vec3::Zero());
  for (int k = 0; k < 3; ++k)
    s.add_owned(100 + k, 0, R, 1e-5, Vec3(0.006, 0, 0.005 - R), Vec3::Zero(), Vec3::Zero());
  SerialCommunicator comm;
  const SurfaceMarkers m = pick_surface_markers(s, g, comm, 20);
  ASSERT_EQ(m.id.size(), 23u);
  for (std::size_t k = 0; k < m.id.size(); ++k) {
    if (m.column[k] == 0) {
      EXPECT_GE(m.id[k], 6);  // the 20 highest of column 0: ids 6..25
    }
  }
  // Column 0 sinks by 1 mm, except one marker thrown 50 mm up (an outlier); column 1 rises by 0.5 mm.
  for (std::size_t i = 0; i < s.n_owned(); ++i) s.x[i][2] += s.x[i][0] < 0.004 ? -1e-3 : 0.5e-3;
  s.x[24][2] += 0.05;  // id 25
  const std::vector<double> tops = marker_tops_now(s, m, comm);
  const nlohmann::json h = height_change(m, tops, 2, 0, 2, R);
  EXPECT_NEAR(h["per_column_percent_of_R"][0].get<double>(), -100.0, 1e-6);
  EXPECT_NEAR(h["per_column_percent_of_R"][1].get<double>(), 50.0, 1e-6);
  EXPECT_NEAR(h["dz_percent_of_R"]["mean"].get<double>(), -25.0, 1e-6);
}

TEST(DepthPacking, JsonRoundTripKeepsEveryField) {
  DepthPacking p = profile({0.5, 0.6});
  p.bulk_phi0 = 0.591;
  p.floor = 1e-3;
  const DepthPacking q = depth_packing_from_json(to_json(p));
  EXPECT_EQ(q.bulk_phi0, p.bulk_phi0);
  EXPECT_EQ(q.floor, p.floor);
  EXPECT_EQ(q.surface, p.surface);
  EXPECT_EQ(q.phi, p.phi);
  EXPECT_EQ(q.count, p.count);
}
