// Load balance along x: exact min-bottleneck cuts against brute force and an independent DP, METIS against
// the exact answer, edge cases, and the rebalance policy (issue 3, item 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "decomposition/load_balance.h"
#include "decomposition/slab_decomposition.h"

using namespace sid;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> prefix_of(const std::vector<double>& c) {
  std::vector<double> p(c.size() + 1, 0.0);
  for (std::size_t i = 0; i < c.size(); ++i) p[i + 1] = p[i] + c[i];
  return p;
}

// Smallest bottleneck over every cut placement, by enumeration; infinity when none is valid.
double brute_force_bottleneck(const std::vector<double>& c, int parts, int m, int m_last) {
  const auto p = prefix_of(c);
  const int n = static_cast<int>(c.size());
  double best = kInf;
  std::function<void(int, int, double)> go = [&](int start, int left, double worst) {
    if (left == 1) {
      if (n - start >= m_last) best = std::min(best, std::max(worst, p[n] - p[start]));
      return;
    }
    for (int e = start + m; e < n; ++e) go(e, left - 1, std::max(worst, p[e] - p[start]));
  };
  go(0, parts, 0.0);
  return best;
}

// Textbook O(parts n^2) dynamic programme: best[e] = min over s of max(best_prev[s], cost(s, e)).
double dp_bottleneck(const std::vector<double>& c, int parts, int m, int m_last) {
  const auto p = prefix_of(c);
  const int n = static_cast<int>(c.size());
  std::vector<double> prev(n + 1, kInf), next(n + 1);
  prev[0] = 0.0;
  for (int r = 0; r < parts; ++r) {
    const int size = r + 1 == parts ? m_last : m;
    std::fill(next.begin(), next.end(), kInf);
    for (int e = size; e <= n; ++e)
      for (int s = 0; s <= e - size; ++s)
        if (prev[s] < kInf) next[e] = std::min(next[e], std::max(prev[s], p[e] - p[s]));
    prev.swap(next);
  }
  return prev[n];
}

// The cuts describe `parts` contiguous parts meeting the size floor, and the reported costs are theirs.
void expect_valid(const ChainPartition& r, const std::vector<double>& c, int parts, int m, int m_last) {
  ASSERT_EQ(static_cast<int>(r.cuts.size()), parts - 1);
  const auto p = prefix_of(c);
  const int n = static_cast<int>(c.size());
  double worst = 0.0;
  for (int k = 0; k < parts; ++k) {
    const int s = k == 0 ? 0 : r.cuts[k - 1];
    const int e = k + 1 == parts ? n : r.cuts[k];
    ASSERT_GE(e - s, k + 1 == parts ? m_last : m) << "part " << k;
    EXPECT_EQ(r.part_costs[k], p[e] - p[s]);
    worst = std::max(worst, p[e] - p[s]);
  }
  EXPECT_EQ(r.max_cost, worst);
}

std::vector<double> random_chain(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool integers = unit(rng) < 0.5;
  std::vector<double> c(n);
  for (double& x : c) {
    if (unit(rng) < 0.3)
      x = 0.0;  // empty columns: a rank may own none
    else
      x = integers ? std::floor(10 * unit(rng)) : unit(rng) * std::exp(4 * unit(rng));
  }
  return c;
}

// The paper's channel, 1600 R = 2 m, in 2R columns, with a bed and a lofted wave near the far end.
std::vector<double> lofted_wave(int n) {
  std::vector<double> c(n);
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) / n;
    c[i] = 0.2 + 10.0 * std::exp(-std::pow((x - 0.92) / 0.03, 2));
  }
  return c;
}

// Largest cost of `w` consecutive columns.
double max_window(const std::vector<double>& c, int w) {
  const auto p = prefix_of(c);
  double best = 0.0;
  for (std::size_t s = 0; s + w <= c.size(); ++s) best = std::max(best, p[s + w] - p[s]);
  return best;
}

// A part holding column i has at least m columns, so it contains some m-window through i: the dearest
// column's cheapest such window bounds every partition from below, and so does the mean.
double size_floor_lower_bound(const std::vector<double>& c, int m) {
  const auto p = prefix_of(c);
  const int n = static_cast<int>(c.size());
  double bound = 0.0;
  for (int i = 0; i < n; ++i) {
    double cheapest = kInf;
    for (int s = std::max(0, i - m + 1); s <= i && s + m <= n; ++s)
      cheapest = std::min(cheapest, p[s + m] - p[s]);
    bound = std::max(bound, cheapest);
  }
  return bound;
}

}  // namespace

TEST(OptimalPartition, MatchesBruteForceOnRandomChains) {
  std::mt19937 rng(42);
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 12);
    const int parts = 1 + static_cast<int>(rng() % 4);
    const int m = 1 + static_cast<int>(rng() % 3);
    const int m_last = static_cast<int>(rng() % 3) == 0 ? m + 1 : m;
    const auto c = random_chain(rng, n);
    const double brute = brute_force_bottleneck(c, parts, m, m_last);
    const PartSizeLimits limits{.min_columns = m, .min_columns_last = m_last};
    if (brute == kInf) {
      EXPECT_THROW(optimal_contiguous_partition(c, parts, limits), std::invalid_argument);
      continue;
    }
    const auto r = optimal_contiguous_partition(c, parts, limits);
    expect_valid(r, c, parts, m, m_last);
    EXPECT_EQ(r.max_cost, brute) << "trial " << trial << " n " << n << " parts " << parts << " m " << m;
    ++checked;
  }
  EXPECT_GT(checked, 1500);
}

TEST(OptimalPartition, MatchesDynamicProgrammingOnThePaperChannel) {
  const auto c = lofted_wave(800);  // 2 m in 2.5 mm columns; 5 mm slabs: 2 columns each
  const auto p = prefix_of(c);
  for (const int parts : {2, 16, 128}) {
    const auto r = optimal_contiguous_partition(c, parts, {.min_columns = 2});
    expect_valid(r, c, parts, 2, 2);
    EXPECT_EQ(r.max_cost, dp_bottleneck(c, parts, 2, 2)) << parts;
    // No split beats the mean or the dearest column; greedy filling to mean + dearest 2-column window always
    // succeeds, so the optimum cannot be worse than that either.
    const double mean = p.back() / parts;
    const double lower = std::max(mean, *std::max_element(c.begin(), c.end()));
    EXPECT_GE(r.max_cost, lower);
    EXPECT_GE(r.max_cost, size_floor_lower_bound(c, 2));
    EXPECT_LE(r.max_cost, mean + max_window(c, 2));
    EXPECT_DOUBLE_EQ(r.mean_cost, mean);
    EXPECT_DOUBLE_EQ(r.imbalance, r.max_cost / mean);
  }
}

TEST(OptimalPartition, ZeroCostColumnsAndRanks) {
  const std::vector<double> zeros(10, 0.0);
  const auto z = optimal_contiguous_partition(zeros, 4, {.min_columns = 2});
  expect_valid(z, zeros, 4, 2, 2);
  EXPECT_EQ(z.max_cost, 0.0);
  EXPECT_EQ(z.imbalance, 1.0);                     // nothing to balance
  EXPECT_EQ(z.cuts, (std::vector<int>{3, 5, 8}));  // so the slabs stay even: 3, 2, 3, 2 columns
  // One loaded column: three ranks get nothing, which is allowed and optimal.
  const std::vector<double> spike = {0, 0, 0, 7, 0, 0, 0, 0};
  for (const int m : {1, 2}) {
    const auto s = optimal_contiguous_partition(spike, 4, {.min_columns = m});
    expect_valid(s, spike, 4, m, m);
    EXPECT_EQ(s.max_cost, 7.0);
    EXPECT_EQ(std::count(s.part_costs.begin(), s.part_costs.end(), 0.0), 3);
    EXPECT_DOUBLE_EQ(s.imbalance, 4.0);
  }
}

TEST(OptimalPartition, MoreRanksThanColumnsIsAnError) {
  const std::vector<double> c = {1, 2, 3};
  try {
    optimal_contiguous_partition(c, 4);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 3 ranks"), std::string::npos) << e.what();
  }
  const std::vector<double> five(5, 1.0);
  try {
    metis_contiguous_partition(five, 3, {.min_columns = 2});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 2 ranks"), std::string::npos) << e.what();
  }
  EXPECT_THROW(optimal_contiguous_partition(std::vector<double>{}, 1), std::invalid_argument);
  EXPECT_THROW(optimal_contiguous_partition(c, 0), std::invalid_argument);
}

TEST(OptimalPartition, RejectsNegativeOrNonFiniteCosts) {
  EXPECT_THROW(optimal_contiguous_partition(std::vector<double>{1, -1}, 1), std::invalid_argument);
  EXPECT_THROW(optimal_contiguous_partition(std::vector<double>{1, std::nan("")}, 1), std::invalid_argument);
  EXPECT_THROW(optimal_contiguous_partition(std::vector<double>{1, kInf}, 2), std::invalid_argument);
  EXPECT_THROW(optimal_contiguous_partition(std::vector<double>{1e308, 1e308}, 2), std::invalid_argument);
}

TEST(OptimalPartition, IsDeterministicAndPutsCutsRightmost) {
  const std::vector<double> c = {1, 1, 1, 1, 1, 1};  // bottleneck 2 with 3 parts; 4 with 2 parts
  EXPECT_EQ(optimal_contiguous_partition(c, 3).cuts, (std::vector<int>{2, 4}));
  EXPECT_EQ(optimal_contiguous_partition(c, 2).cuts, (std::vector<int>{3}));
  const std::vector<double> slack = {1, 0, 0, 0, 5};  // any cut in 1..4 gives 5: the rightmost is kept
  EXPECT_EQ(optimal_contiguous_partition(slack, 2).cuts, (std::vector<int>{4}));
  const auto a = optimal_contiguous_partition(lofted_wave(800), 37, {.min_columns = 2});
  const auto b = optimal_contiguous_partition(lofted_wave(800), 37, {.min_columns = 2});
  EXPECT_EQ(a.cuts, b.cuts);
}

TEST(MetisPartition, ContiguousValidAndNeverBetterThanTheOptimum) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 80);
    const int m = 1 + static_cast<int>(rng() % 2);
    const int parts = 2 + static_cast<int>(rng() % std::max(1, std::min(12, n / m - 1)));
    if ((parts - 1) * m + m > n) continue;
    const auto c = random_chain(rng, n);
    MetisReport report;
    const auto metis = metis_contiguous_partition(c, parts, {.min_columns = m}, &report);
    expect_valid(metis, c, parts, m, m);
    EXPECT_GE(report.runs, 1);
    const auto best = optimal_contiguous_partition(c, parts, {.min_columns = m});
    EXPECT_GE(metis.max_cost, best.max_cost) << "trial " << trial;
  }
}

TEST(ChoosePartition, UniformCostsTieAndTheTieGoesToTheOptimum) {
  const std::vector<double> c(64, 1.0);
  const auto choice = choose_partition(c, 8);
  ASSERT_TRUE(choice.metis_error.empty()) << choice.metis_error;
  EXPECT_EQ(choice.optimal.max_cost, 8.0);
  EXPECT_EQ(choice.metis.max_cost, 8.0);  // a perfect split exists and METIS finds it
  EXPECT_EQ(choice.winner, Partitioner::kOptimal);
  EXPECT_EQ(choice.best().cuts, choice.optimal.cuts);
  EXPECT_EQ(choice.metis.imbalance, 1.0);
}

TEST(ChoosePartition, KeepsTheLowerBottleneckAndLogsBoth) {
  const auto c = lofted_wave(800);
  const auto choice = choose_partition(c, 64, {.min_columns = 2});
  ASSERT_TRUE(choice.metis_error.empty()) << choice.metis_error;
  EXPECT_EQ(choice.best().max_cost, std::min(choice.optimal.max_cost, choice.metis.max_cost));
  const std::string line = describe(choice);
  EXPECT_NE(line.find("64 ranks"), std::string::npos) << line;
  EXPECT_NE(line.find("optimal max/mean"), std::string::npos) << line;
  EXPECT_NE(line.find("metis max/mean"), std::string::npos) << line;
  EXPECT_NE(line.find("kept"), std::string::npos) << line;
}

TEST(SlabDecomposition, BalancedCutsPassGeometryValidation) {
  // End column 0.1 w: the last slab needs one column more, and the balancer must be told so.
  const SlabGeometry g{.x_lo = 0, .x_hi = 14.1 * 2.5e-3, .column_width = 2.5e-3, .min_thickness = 3.125e-3};
  const auto one = SlabDecomposition::uniform(g, 1);
  std::vector<double> cost(one.columns(), 0.0);
  cost.back() = 1.0;  // everything in the short end column pulls the last cut right
  const PartSizeLimits limits{.min_columns = one.min_columns_per_slab(),
                              .min_columns_last = one.min_columns_last_slab()};
  for (int k = 1; k <= one.max_ranks(); ++k) {
    const auto choice = choose_partition(cost, k, limits);
    const auto d = SlabDecomposition::from_cuts(g, choice.best().cuts);
    EXPECT_EQ(d.ranks(), k);
  }
}

TEST(LoadBalancePolicy, RebalancesEveryNRebuildsOrAboveTheThreshold) {
  const RebalancePolicy p{.every_rebuilds = 10, .max_imbalance = 1.2};
  EXPECT_FALSE(p.should_rebalance(9, 1.1));
  EXPECT_TRUE(p.should_rebalance(10, 1.0));
  EXPECT_TRUE(p.should_rebalance(0, 1.21));
  EXPECT_FALSE(p.should_rebalance(0, 1.2));
  // Best cuts still at 4.45 (size floor): only a further 20 % drift counts.
  EXPECT_FALSE(p.should_rebalance(0, 5.0, 4.45));
  EXPECT_TRUE(p.should_rebalance(0, 5.4, 4.45));
  const RebalancePolicy never{.every_rebuilds = 0, .max_imbalance = 0};
  EXPECT_FALSE(never.should_rebalance(1000000, 100.0));
}

// The comparison table of docs/decomposition.md: prints it, and checks each row against the bounds.
TEST(LoadBalanceComparison, SyntheticProfilesOnThePaperChannel) {
  // Cost per column of an n-column chain; the spike is one column holding 200 ordinary columns' work.
  const auto profile = [](const std::string& name, int n) {
    if (name == "lofted wave") return lofted_wave(n);
    std::vector<double> c(n, 1.0);
    if (name == "linear ramp") {
      for (int i = 0; i < n; ++i) c[i] = (i + 0.5) / n;
    }
    if (name == "spike") c[n / 3] = 200.0;
    return c;
  };
  struct Grid {
    const char* name;
    int columns;
    int min_columns;
  };
  // 2 m channel: 2R = 2.5 mm columns need 2 per 3.125 mm slab, R = 1.25 mm columns need 3.
  const std::vector<Grid> grids = {{"2R", 800, 2}, {"R", 1600, 3}};
  std::printf("| profile | columns | ranks | max(mean, max col) | size-floor bound | optimal | METIS ");
  std::printf("| METIS runs | winner | t_opt ms | t_metis ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& grid : grids) {
    for (const std::string name : {"uniform", "linear ramp", "spike", "lofted wave"}) {
      const std::vector<double> c = profile(name, grid.columns);
      for (const int parts : {2, 16, 128, 512}) {
        const PartSizeLimits limits{.min_columns = grid.min_columns};
        if ((parts - 1) * grid.min_columns + grid.min_columns > grid.columns) {
          EXPECT_THROW(choose_partition(c, parts, limits), std::invalid_argument);
          std::printf("| %s | %d (%s) | %d | - | - | too many ranks | | | | | |\n", name.c_str(),
                      grid.columns, grid.name, parts);
          continue;
        }
        const auto t0 = std::chrono::steady_clock::now();
        const auto opt = optimal_contiguous_partition(c, parts, limits);
        const auto t1 = std::chrono::steady_clock::now();
        MetisReport rep;
        const auto metis = metis_contiguous_partition(c, parts, limits, &rep);
        const auto t2 = std::chrono::steady_clock::now();
        const double mean = opt.mean_cost;
        const double lower = std::max(mean, *std::max_element(c.begin(), c.end()));
        const double floor_bound = std::max(mean, size_floor_lower_bound(c, grid.min_columns));
        EXPECT_GE(opt.max_cost, lower * (1 - 1e-12));
        EXPECT_GE(opt.max_cost, floor_bound * (1 - 1e-12));
        EXPECT_LE(opt.max_cost, mean + max_window(c, grid.min_columns) + 1e-9 * mean);
        EXPECT_LE(opt.max_cost, metis.max_cost);
        const char* winner = metis.max_cost < opt.max_cost    ? "METIS"
                             : metis.max_cost == opt.max_cost ? "tie"
                                                              : "optimal";
        std::printf("| %s | %d (%s) | %d | %.4f | %.4f | %.4f | %.4f | %d%s | %s | %.2f | %.2f |\n",
                    name.c_str(), grid.columns, grid.name, parts, lower / mean, floor_bound / mean,
                    opt.imbalance, metis.imbalance, rep.runs, rep.repaired ? " (repaired)" : "", winner,
                    std::chrono::duration<double, std::milli>(t1 - t0).count(),
                    std::chrono::duration<double, std::milli>(t2 - t1).count());
      }
    }
  }
}
