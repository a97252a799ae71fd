#pragma once
// "Reproduces the paper to its printed rounding": |value - printed| <= half a unit of the last printed digit.
#include <gtest/gtest.h>

#include <cmath>

namespace sid::test {

// printed has `decimals` digits after the decimal point.
inline ::testing::AssertionResult RoundsTo(double value, double printed, int decimals) {
  const double half_unit = 0.5 * std::pow(10.0, -decimals);
  if (std::abs(value - printed) <= half_unit * (1 + 1e-9)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << value << " does not round to the printed " << printed << " (" << decimals << " decimals)";
}

// printed has `digits` significant digits (e.g. 2.166e-4 has 4).
inline ::testing::AssertionResult RoundsToSignificant(double value, double printed, int digits) {
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(printed))) - digits + 1);
  if (std::abs(value - printed) <= 0.5 * unit * (1 + 1e-9)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << value << " does not round to the printed " << printed << " (" << digits << " significant digits)";
}

}  // namespace sid::test
