// The bracketing solvers behind the loft-depth and critical-radius answers.
#include <gtest/gtest.h>

#include <cmath>

#include "theory/root_find.h"

using namespace sid::theory;

TEST(TheoryRootFind, BisectFindsBracketedRoot) {
  const auto r = bisect([](double x) { return x * x - 2; }, 0.0, 2.0);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, std::sqrt(2.0), 1e-15);
  // Decreasing function, root at an end point.
  EXPECT_EQ(*bisect([](double x) { return 1 - x; }, 1.0, 3.0), 1.0);
}

TEST(TheoryRootFind, BisectRefusesNoBracketOrNaN) {
  EXPECT_FALSE(bisect([](double x) { return x * x + 1; }, -1.0, 1.0));
  EXPECT_FALSE(bisect([](double) { return std::nan(""); }, 0.0, 1.0));
}

// A function positive in two bands: the deepest down-crossing is the one reported.
TEST(TheoryRootFind, LastDowncrossingTakesTheDeepestRoot) {
  // f > 0 below 1e-3, < 0 on (1e-3, 1e-2), > 0 on (1e-2, 1), < 0 above 1.
  const auto f = [](double x) { return -(x - 1e-3) * (x - 1e-2) * (x - 1.0); };
  const auto r = last_downcrossing_log(f, 1e-6, 10.0);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, 1.0, 1e-12);
  // Roots spread over decades are resolved by the log grid.
  const auto g = [](double x) { return 3e-9 - x; };
  EXPECT_NEAR(*last_downcrossing_log(g, 1e-12, 1e3), 3e-9, 1e-22);
}

TEST(TheoryRootFind, LastDowncrossingReportsAbsence) {
  EXPECT_FALSE(last_downcrossing_log([](double) { return -1.0; }, 1e-6, 1.0));  // never positive
  EXPECT_FALSE(last_downcrossing_log([](double) { return 1.0; }, 1e-6, 1.0));   // never comes down
  EXPECT_FALSE(last_downcrossing_log([](double) { return 1.0; }, 0.0, 1.0));    // bad interval
}

TEST(TheoryRootFind, ExpandUntil) {
  EXPECT_EQ(*expand_until([](double x) { return x > 10; }, 1.0, 2.0, 1e3), 16.0);
  EXPECT_FALSE(expand_until([](double) { return false; }, 1.0, 2.0, 1e3));
}
