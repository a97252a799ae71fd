#pragma once
#include <mpi.h>

#include <string>

namespace sid {

struct PrepareOptions {
  std::string config;
  std::string output_dir;  // empty: ./<config stem>
  bool quiet = false;
  bool resume = false;  // continue a preparation stopped by a signal (its stage checkpoint in output_dir)
};

// Exit code of a preparation stopped by SIGTERM / SIGUSR1 after writing its stage checkpoint.
constexpr int kPrepareCheckpointed = 75;

// `sid prepare`: fill, settle, shave and measure a channel (or resettle an existing bed with a new material).
// Returns the process exit code.
int prepare_command(const PrepareOptions& opt, MPI_Comm comm);

}  // namespace sid
