// The one-rank communicator and the exact fixed-point sum that rank-invariant reducers rely on.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "decomposition/communicator.h"

using namespace sid;

TEST(Communicator, SerialReductionsAreTheIdentity) {
  SerialCommunicator c;
  std::vector<double> v = {1.5, -2.0, 3.25};
  c.sum(std::span<double>(v));
  c.max(std::span<double>(v));
  EXPECT_EQ(v, (std::vector<double>{1.5, -2.0, 3.25}));
  EXPECT_EQ(c.sum_all(7), 7);
  EXPECT_TRUE(c.any(true));
  EXPECT_FALSE(c.any(false));
  const std::vector<int> mine = {4, 5, 6};
  EXPECT_EQ(c.gather(mine), mine);
}

// Summing the same numbers in any grouping gives the same bits: split 1000 values into "ranks" of random
// sizes, exact-sum each part, add the parts' integers (what an MPI_SUM over int64 does), compare.
TEST(Communicator, ExactSumDoesNotDependOnTheGrouping) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  std::vector<double> x(1000);
  for (double& e : x) e = u(rng);
  const double q = 1e-15;
  auto grouped = [&](int parts) {
    std::vector<double> order = x;
    std::shuffle(order.begin(), order.end(), rng);
    double total = 0;
    std::int64_t acc = 0;
    const std::size_t per = order.size() / parts + 1;
    for (std::size_t k = 0; k < order.size(); k += per) {
      std::int64_t part = 0;
      for (std::size_t m = k; m < std::min(order.size(), k + per); ++m) {
        std::vector<double> one = {order[m]};
        SerialCommunicator c;
        c.exact_sum(std::span<double>(one), q);
        part += static_cast<std::int64_t>(std::llround(one[0] / q));
      }
      acc += part;
    }
    total = static_cast<double>(acc) * q;
    return total;
  };
  const double a = grouped(1), b = grouped(3), c = grouped(7);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  double plain = 0;
  for (double e : x) plain += e;
  EXPECT_NEAR(a, plain, 1000 * q);
  std::vector<double> huge = {1e10};
  SerialCommunicator s;
  EXPECT_THROW(s.exact_sum(std::span<double>(huge), 1e-15), std::overflow_error);
}
