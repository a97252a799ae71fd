#pragma once
// Wall-clock durations for progress lines and ETAs.
#include <cmath>
#include <cstdio>
#include <string>

namespace sid {

// h:mm:ss, or --:--:-- when the estimate is not known yet.
inline std::string hms(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const long t = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

}  // namespace sid
