#pragma once
#include <string>

namespace sid {

struct RunOptions {
  std::string config;
  std::string output_dir;  // empty: ./<config stem>
  bool quiet = false;
};

// `sid run`: returns the process exit code. Errors in the config are reported, not thrown.
int run_command(const RunOptions& opt);

}  // namespace sid
