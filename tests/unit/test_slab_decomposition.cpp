// Slab geometry along x: column grid, owner lookup, neighbours, and the rank-count limit (issue 3, items 1,
// 3).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "decomposition/slab_decomposition.h"

using namespace sid;

namespace {

// R = 1.25 mm: pair cutoff 2R + skin R/2 = 3.125 mm, sensor columns 2R = 2.5 mm.
constexpr double kR = 1.25e-3;
constexpr double kCutoffSkin = 2 * kR + kR / 2;

SlabGeometry channel(double length, double column = 2 * kR, bool periodic = false) {
  return {.x_lo = 0.0,
          .x_hi = length,
          .column_width = column,
          .min_thickness = kCutoffSkin,
          .periodic_x = periodic};
}

std::string message_of(const auto& make) {
  try {
    make();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

// Most slabs by exhaustive search over cut subsets, thickness from the column edges themselves.
int brute_force_max_slabs(const SlabGeometry& g, int columns) {
  const auto edge = [&](int k) { return k == columns ? g.x_hi : g.x_lo + k * g.column_width; };
  int best = 1;
  for (unsigned mask = 0; mask < (1u << (columns - 1)); ++mask) {
    int prev = 0, slabs = 0;
    bool thick = true;
    for (int k = 1; k <= columns; ++k) {
      if (k < columns && !(mask & (1u << (k - 1)))) continue;
      thick = thick && edge(k) - edge(prev) >= g.min_thickness;
      prev = k;
      ++slabs;
    }
    if (thick) best = std::max(best, slabs);
  }
  return best;
}

}  // namespace

TEST(SlabDecomposition, ColumnsCoverTheBoxAndTheLastMayBeShort) {
  const auto d = SlabDecomposition::uniform(channel(0.0357), 1);
  EXPECT_EQ(d.columns(), 15);  // 14 full columns of 2.5 mm and one of 0.7 mm
  EXPECT_DOUBLE_EQ(d.column_edge(14), 0.035);
  EXPECT_EQ(d.column_edge(15), 0.0357);
  EXPECT_EQ(d.min_columns_per_slab(), 2);   // 5 mm >= 3.125 mm > 2.5 mm
  EXPECT_EQ(d.min_columns_last_slab(), 2);  // 2.5 + 0.7 = 3.2 mm is enough
  // 2 m / 2.5 mm is 800 up to round-off, which must not add a 1e-13 m column.
  EXPECT_EQ(SlabDecomposition::column_count(2.0, 2 * kR), 800);
  EXPECT_EQ(SlabDecomposition::column_count(2.0, kR), 1600);
  EXPECT_EQ(SlabDecomposition::column_count(2.0 + 1e-4, 2 * kR), 801);
}

TEST(SlabDecomposition, ShortEndColumnCanNeedOneMoreColumnInTheLastSlab) {
  // 14.1 columns: the end column is 0.1 w, and 2.5 + 0.25 mm < 3.125 mm, so the last slab needs 3 columns.
  const auto d = SlabDecomposition::uniform(channel(14.1 * 2 * kR), 1);
  EXPECT_EQ(d.columns(), 15);
  EXPECT_EQ(d.min_columns_per_slab(), 2);
  EXPECT_EQ(d.min_columns_last_slab(), 3);
  EXPECT_EQ(d.max_ranks(), 7);  // 6 slabs of 2 columns + one of 3
}

TEST(SlabDecomposition, MaxRanksMatchesExhaustiveSearch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double w = 0.1 + unit(rng);
    const int columns = 1 + static_cast<int>(unit(rng) * 12);
    const double length = (columns - 1 + 0.05 + 0.95 * unit(rng)) * w;  // last column 5 % to 100 % of w
    const SlabGeometry g{
        .x_lo = -0.3, .x_hi = -0.3 + length, .column_width = w, .min_thickness = 3.5 * w * unit(rng)};
    ASSERT_EQ(SlabDecomposition::column_count(length, w), columns);
    EXPECT_EQ(SlabDecomposition::max_ranks(length, g.min_thickness, w), brute_force_max_slabs(g, columns))
        << "length " << length << " w " << w << " min " << g.min_thickness;
  }
}

TEST(SlabDecomposition, MaxRanksOfThePaperChannel) {
  // 1600 R = 2 m. Without snapping, 2 m / 3.125 mm = 640 slabs; snapping to 2R columns means 2 columns
  // (5 mm) per slab, so 400; with R columns, 3 columns (3.75 mm) per slab, so 533.
  EXPECT_EQ(SlabDecomposition::max_ranks(2.0, kCutoffSkin, kCutoffSkin), 640);
  EXPECT_EQ(SlabDecomposition::max_ranks(2.0, kCutoffSkin, 2 * kR), 400);
  EXPECT_EQ(SlabDecomposition::max_ranks(2.0, kCutoffSkin, kR), 533);
  EXPECT_EQ(SlabDecomposition::max_ranks(0.0357, kCutoffSkin, 2 * kR), 7);
}

TEST(SlabDecomposition, TooManyRanksNamesTheMaximum) {
  const auto g = channel(0.0357);
  const std::string msg = message_of([&] { SlabDecomposition::uniform(g, 12); });
  EXPECT_NE(msg.find("12 ranks requested"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.0357 m channel"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.003125 m (pair cutoff + skin)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.0025 m columns (the sensor pitch"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at most 7"), std::string::npos) << msg;
  EXPECT_NE(message_of([&] {
              SlabDecomposition::from_cuts(g, {2, 4, 6, 8, 10, 12, 13});
            }).find("at most 7"),
            std::string::npos);
  EXPECT_NO_THROW(SlabDecomposition::uniform(g, 7));
  EXPECT_THROW(SlabDecomposition::uniform(g, 0), std::invalid_argument);
}

TEST(SlabDecomposition, UniformIsValidForEveryRankCountUpToTheMaximum) {
  for (const double length : {0.0357, 14.1 * 2 * kR, 0.05, 0.2}) {
    const auto g = channel(length);
    const int max = SlabDecomposition::max_ranks(length, kCutoffSkin, 2 * kR);
    for (int k = 1; k <= max; ++k) {
      const auto d = SlabDecomposition::uniform(g, k);
      ASSERT_EQ(d.ranks(), k);
      EXPECT_EQ(d.lo(0), 0.0);
      EXPECT_EQ(d.hi(k - 1), length);
      for (int r = 0; r < k; ++r) {
        if (k > 1) {
          EXPECT_GE(d.thickness(r), kCutoffSkin) << "length " << length << " k " << k << " r " << r;
        }
        if (r > 0) {
          EXPECT_EQ(d.lo(r), d.hi(r - 1));
        }
      }
    }
    EXPECT_THROW(SlabDecomposition::uniform(g, max + 1), std::invalid_argument);
  }
  // Whole columns only and room to spare: column counts differ by at most one.
  const auto d = SlabDecomposition::uniform(channel(0.2), 13);  // 80 columns
  for (int r = 0; r < 13; ++r) {
    const int n = d.end_column(r) - d.first_column(r);
    EXPECT_TRUE(n == 6 || n == 7) << n;
  }
}

TEST(SlabDecomposition, OwnerAtAndAroundCuts) {
  const auto d =
      SlabDecomposition::from_cuts(channel(0.02), {2, 5});  // 8 columns: [0,5) [5,12.5) [12.5,20) mm
  ASSERT_EQ(d.ranks(), 3);
  EXPECT_DOUBLE_EQ(d.lo(1), 0.005);
  EXPECT_DOUBLE_EQ(d.lo(2), 0.0125);
  const double below = -std::numeric_limits<double>::infinity();
  for (int r = 1; r < 3; ++r) {
    EXPECT_EQ(d.owner(d.lo(r)), r);  // a face belongs to the slab above it
    EXPECT_EQ(d.owner(std::nextafter(d.lo(r), below)), r - 1);
  }
  EXPECT_EQ(d.owner(0.0), 0);
  EXPECT_EQ(d.owner(-1.0), 0);  // outside: clamped to the end ranks
  EXPECT_EQ(d.owner(0.02), 2);
  EXPECT_EQ(d.owner(5.0), 2);
  EXPECT_EQ(d.owner(std::nan("")), 0);
  EXPECT_EQ(d.left(0), -1);
  EXPECT_EQ(d.right(2), -1);
}

TEST(SlabDecomposition, OwnerAgreesWithSlabBoundsAtEveryColumnEdge) {
  // An offset box, where x_lo + k w and (x - x_lo) / w round differently.
  const SlabGeometry g{.x_lo = -0.3, .x_hi = 0.7, .column_width = 0.01, .min_thickness = 0.025};
  const auto d = SlabDecomposition::uniform(g, 17);
  const double below = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < d.columns(); ++k) {
    EXPECT_EQ(d.column_of(d.column_edge(k)), k);
    if (k > 0) {
      EXPECT_EQ(d.column_of(std::nextafter(d.column_edge(k), below)), k - 1);
    }
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(g.x_lo, g.x_hi);
  for (int i = 0; i < 10000; ++i) {
    const double p = x(rng);
    const int r = d.owner(p);
    ASSERT_TRUE(d.lo(r) <= p && p < d.hi(r)) << p;
  }
}

TEST(SlabDecomposition, NeighboursWithAndWithoutPeriodicX) {
  const auto open = SlabDecomposition::uniform(channel(0.05), 4);
  const auto ring = SlabDecomposition::uniform(channel(0.05, 2 * kR, true), 4);
  for (int r = 0; r < 4; ++r) {
    EXPECT_EQ(open.left(r), r == 0 ? -1 : r - 1);
    EXPECT_EQ(open.right(r), r == 3 ? -1 : r + 1);
    EXPECT_EQ(ring.left(r), (r + 3) % 4);
    EXPECT_EQ(ring.right(r), (r + 1) % 4);
  }
  const auto pair = SlabDecomposition::uniform(channel(0.05, 2 * kR, true), 2);
  EXPECT_EQ(pair.left(0), 1);
  EXPECT_EQ(pair.right(0), 1);
  const auto single = SlabDecomposition::uniform(channel(0.05, 2 * kR, true), 1);
  EXPECT_EQ(single.left(0), 0);
  EXPECT_EQ(single.right(0), 0);
  EXPECT_EQ(SlabDecomposition::uniform(channel(0.05), 1).left(0), -1);
}

TEST(SlabDecomposition, FromCutsRejectsBadCuts) {
  const auto g = channel(0.02);  // 8 columns
  EXPECT_NE(message_of([&] {
              SlabDecomposition::from_cuts(g, {5, 2});
            }).find("strictly increasing"),
            std::string::npos);
  EXPECT_THROW(SlabDecomposition::from_cuts(g, {2, 2}), std::invalid_argument);
  EXPECT_THROW(SlabDecomposition::from_cuts(g, {0, 4}), std::invalid_argument);
  EXPECT_THROW(SlabDecomposition::from_cuts(g, {4, 8}), std::invalid_argument);
  const std::string thin = message_of([&] { SlabDecomposition::from_cuts(g, {1, 5}); });
  EXPECT_NE(thin.find("slab 0"), std::string::npos) << thin;
  EXPECT_NE(thin.find("thinner than 0.003125 m (pair cutoff + skin)"), std::string::npos) << thin;
  EXPECT_NE(message_of([&] { SlabDecomposition::from_cuts(g, {3, 7}); }).find("slab 2"), std::string::npos);
  EXPECT_EQ(SlabDecomposition::from_cuts(g, {3, 5}).cuts(), (std::vector<int>{3, 5}));
}

TEST(SlabDecomposition, SingleRankIgnoresThickness) {
  const auto g = channel(0.002);  // thinner than one slab: one rank with no inter-rank halo is still fine
  EXPECT_EQ(SlabDecomposition::max_ranks(0.002, kCutoffSkin, 2 * kR), 1);
  const auto d = SlabDecomposition::uniform(g, 1);
  EXPECT_EQ(d.owner(0.001), 0);
  EXPECT_EQ(d.min_columns_last_slab(), 1);
  EXPECT_NE(message_of([&] { SlabDecomposition::uniform(g, 2); }).find("at most 1"), std::string::npos);
}

TEST(SlabDecomposition, RejectsBadGeometry) {
  EXPECT_THROW(SlabDecomposition::uniform({.x_lo = 1, .x_hi = 1, .column_width = 0.1}, 1),
               std::invalid_argument);
  EXPECT_THROW(SlabDecomposition::uniform({.x_lo = 0, .x_hi = 1, .column_width = 0}, 1),
               std::invalid_argument);
  EXPECT_THROW(SlabDecomposition::uniform({.x_lo = 0, .x_hi = std::nan(""), .column_width = 0.1}, 1),
               std::invalid_argument);
  EXPECT_THROW(
      SlabDecomposition::uniform({.x_lo = 0, .x_hi = 1, .column_width = 0.1, .min_thickness = -1}, 1),
      std::invalid_argument);
  EXPECT_THROW(SlabDecomposition::max_ranks(1.0, 0.1, 1e-12), std::invalid_argument);  // 1e12 columns
}
