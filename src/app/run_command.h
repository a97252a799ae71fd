#pragma once
#include <mpi.h>

#include <string>

namespace sid {

struct RunOptions {
  std::string config;
  std::string output_dir;  // empty: ./<config stem>
  bool quiet = false;
  bool overwrite = false;       // a new run may replace the earlier run's files in its directory
  bool accept_changes = false;  // a resume may apply a RUN/config.toml edited since its checkpoint
  std::string export_liggghts;  // non-empty: write the initial state as a LIGGGHTS bed + deck there and stop
  std::string resume;    // non-empty: continue the run in this directory from its newest valid checkpoint
  long long steps = -1;  // >= 0: total steps (overrides [run] steps; with --resume to extend a run)
};

// Exit code of a run stopped by SIGTERM / SIGUSR1 after writing a checkpoint (EX_TEMPFAIL: try again).
constexpr int kExitCheckpointed = 75;

// `sid run`: returns the process exit code. Errors in the config are reported, not thrown.
int run_command(const RunOptions& opt, MPI_Comm comm);

}  // namespace sid
