#pragma once
#include <string>

namespace sid {

struct RunOptions {
  std::string config;
  std::string output_dir;  // empty: ./<config stem>
  bool quiet = false;
  std::string export_liggghts;  // non-empty: write the initial state as a LIGGGHTS bed + deck there and stop
};

// `sid run`: returns the process exit code. Errors in the config are reported, not thrown.
int run_command(const RunOptions& opt);

}  // namespace sid
