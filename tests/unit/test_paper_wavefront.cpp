// The paper's F_m rule (the authors' analysis script, sensors/paper_wavefront.h) on synthetic detector fields
// whose answer is known by hand: which columns and rows it reads, the mean over Z entries with 4 empty ones,
// empty bins left out, and the paper-bed columns on a shallower bed.
#include <gtest/gtest.h>

#include "sensors/paper_wavefront.h"

using namespace sid;

namespace {

constexpr double R = 1.25e-3;

// A 400 R channel of 4 R columns and `depth_R / 4` rows; each detector's f_max = 1000 c + r (column, row).
SensorRecord record(double depth_R, bool empty_column_5 = false) {
  const SensorGeometry g(0.0, 400 * R, 0.0, depth_R * R, 4 * R);
  SensorRecord rec(g, SensorSettings{}, R, 10, 1e-5);
  nlohmann::json state = nlohmann::json::array();
  for (int c = 0; c < g.columns(); ++c)
    for (int r = 0; r < g.rows(); ++r) {
      SensorDetector d;
      d.samples = (empty_column_5 && c == 5) ? 0 : 100;
      d.f_max = 1000.0 * c + r;
      d.delta_m = 2.0 * d.f_max, d.v_m = 3.0 * d.f_max;
      state.push_back(d.to_json());
    }
  rec.restore(state);
  return rec;
}

// The value by hand: columns c = 2 .. Z-3 (0-based), rows 0 .. rows-4 (not the 3 at the floor), sum / Z.
double by_hand(int Z, int rows, int skip_column = -1) {
  double sum = 0;
  for (int c = 2; c <= Z - 3; ++c) {
    if (c == skip_column) continue;
    double s = 0;
    for (int r = 0; r < rows - 3; ++r) s += 1000.0 * c + r;
    sum += s / (rows - 3);
  }
  return sum / Z;
}

}  // namespace

TEST(PaperWavefront, ReadsTheFirstColumnsAndAveragesOverZEntries) {
  const SensorRecord rec = record(80);  // 20 rows: columns 2..17 (centres 10 R .. 70 R)
  const PaperWavefront p = paper_wavefront(rec);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.depth_rows, 20);
  EXPECT_EQ(p.first_column, 2);
  EXPECT_EQ(p.last_column, 17);
  EXPECT_NEAR(p.x_from_R, 10.0, 1e-9);
  EXPECT_NEAR(p.x_to_R, 70.0, 1e-9);
  EXPECT_NEAR(p.F_m, by_hand(20, 20), 1e-9);
  EXPECT_NEAR(p.delta_m, 2.0 * by_hand(20, 20), 1e-9);
  EXPECT_NEAR(p.v_m, 3.0 * by_hand(20, 20), 1e-9);
  // The mean over the used columns has no empty entries: 16 / 20 of it is the published value.
  EXPECT_EQ(p.F_columns.n, 16);
  EXPECT_NEAR(p.F_columns.mean * 16.0 / 20.0, p.F_m, 1e-9);
}

TEST(PaperWavefront, EmptyBinsAreLeftOutLikeNanmean) {
  const PaperWavefront p = paper_wavefront(record(80, true));
  EXPECT_EQ(p.F_columns.n, 15);
  EXPECT_NEAR(p.F_m, by_hand(20, 20, 5), 1e-9);
}

TEST(PaperWavefront, PaperBedColumnsOnAShallowerBed) {
  // Z = 40 (the paper's 160 R bed at 4 R pitch) read on a 80 R bed: columns 2..37, rows of this bed.
  const PaperWavefront p = paper_wavefront(record(80), 40);
  EXPECT_EQ(p.last_column, 37);
  EXPECT_NEAR(p.x_to_R, 150.0, 1e-9);
  EXPECT_NEAR(p.F_m, by_hand(40, 20), 1e-9);
}

TEST(PaperWavefront, BedTooShallowForTheRuleSaysSo) {
  const PaperWavefront p = paper_wavefront(record(16));  // 4 rows: no column 3 .. Z-2
  EXPECT_FALSE(p.ok());
  EXPECT_TRUE(to_json(p).contains("none_reason"));
}
