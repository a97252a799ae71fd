#pragma once
#include <string>

namespace sid {

struct PrepareOptions {
  std::string config;
  std::string output_dir;  // empty: ./<config stem>
  bool quiet = false;
};

// `sid prepare`: fill, settle, shave and measure a channel (or resettle an existing bed with a new material).
// Returns the process exit code.
int prepare_command(const PrepareOptions& opt);

}  // namespace sid
