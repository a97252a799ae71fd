#pragma once
// The files of a `sid run` directory and when each is written: thermo.csv, trajectory.dump, H5MD snapshots,
// checkpoints (the newest checkpoint_keep kept), final.dump and summary.json. docs/output.md lists them.
#include <mpi.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "channel/impact_stage.h"
#include "decomposition/domain_exchange.h"
#include "engine/runner.h"
#include "engine/simulation.h"
#include "io/config.h"

namespace sid {

class RunOutputs {
 public:
  // A resumed run appends to thermo.csv and trajectory.dump, first cut back to its checkpoint's step; a new
  // one starts them with the t = 0 state (call after the setup pass).
  RunOutputs(std::filesystem::path dir, const RunConfig& cfg, Simulation& sim, DomainExchange& ex,
             MPI_Comm comm, bool resuming);
  ~RunOutputs();
  // Thermo rows, snapshots, trajectory frames and periodic checkpoints on the runner's step schedule.
  void schedule(Runner& runner);
  void write_thermo();
  void write_snapshot();
  void write_frame();
  // checkpoints/step_<N>.h5 with the runner's state; returns its path.
  std::string write_checkpoint(const Runner& runner);
  // Flushes thermo.csv and closes trajectory.dump (throws when a write failed).
  void close();
  // The end state: final checkpoint, a last snapshot when off schedule, final.dump. Returns the checkpoint.
  std::string finish(const Runner& runner);

 private:
  void flush_appended();  // rank 0: thermo.csv and trajectory.dump on disk (before a checkpoint)

  std::filesystem::path dir_;
  const RunConfig& cfg_;
  Simulation& sim_;
  DomainExchange& ex_;
  MPI_Comm comm_;
  bool root_;
  std::string config_text_;
  std::ofstream thermo_;
  std::FILE* traj_ = nullptr;
};

// summary.json of a finished run: counts, energies, timing per phase, decomposition, and the stage's
// results (`results` keys are merged in).
void write_run_summary(const std::filesystem::path& dir, const RunConfig& cfg, const std::string& config_path,
                       const Simulation& sim, DomainExchange& ex, const Runner& runner, std::int64_t n0,
                       const std::string& resumed_from, const std::string& final_checkpoint,
                       const nlohmann::json& results);

// What an impact run reports: why it ended, the start sequence's counts, the front speed.
nlohmann::json impact_summary(const ImpactStage& impact);

}  // namespace sid
