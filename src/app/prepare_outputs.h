#pragma once
// The files of a `sid prepare` directory: prepare_log.csv while it runs, the stage checkpoint of a stopped
// preparation, and the prepared bed with its measurements (bed.h5, bed.data, bed.dump, packing_slices.csv,
// packing_voronoi.csv, overlap_vs_depth.csv, use_this_bed.toml, summary.json). docs/preparation.md.
#include <mpi.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "channel/prepare_plan.h"
#include "channel/settle_stages.h"
#include "decomposition/domain_exchange.h"
#include "engine/runner.h"
#include "io/config.h"

namespace sid {

// One row per fill / relax / settle block (flushed: the log shows the progress of long preparations), with
// the stress state by thirds of the bed (collective: every rank calls it, rank 0 writes).
class PrepareLog {
 public:
  PrepareLog(const std::filesystem::path& dir, const Simulation& sim, Communicator& cm, bool append);
  void operator()(const char* stage, const GlobalSettle& gs);

 private:
  const Simulation& sim_;
  Communicator& cm_;
  std::ofstream log_;
};

// The checkpoint a stop signal leaves: the state, the configuration and the runner's place in its stages.
std::string stage_checkpoint_path(const std::filesystem::path& dir);
// `placed`: the grains the preparation started with (the summary's lost_grains after a resume).
void write_stage_checkpoint(const std::filesystem::path& dir, const RunConfig& cfg, const Simulation& sim,
                            const Runner& runner, std::int64_t placed, MPI_Comm comm);

// What the summary reports of the preparation itself.
struct PrepareRecord {
  std::string config_path, preset;
  double target_phi = 0;
  std::int64_t placed = 0;
  std::uint64_t fill_steps = 0, settle_steps = 0;
  int intervals = 0;
  GlobalSettle last;
  nlohmann::json fill_recipe;     // the friction the bed came to rest at before the final material
  std::string bed_preset;         // the preset of the pour the bed comes from ("" when not known)
  std::uint64_t relax_steps = 0;  // a resettle's relax stage
};

// Measures the settled bed (slice and Voronoi packing, overlaps and vertical stress against depth) and writes
// every file of the prepared bed; removes the stage checkpoint. Collective.
void write_prepared_bed(const std::filesystem::path& dir, const RunConfig& cfg, const PreparePlan& plan,
                        const Simulation& sim, DomainExchange& ex, MPI_Comm comm, const Runner& runner,
                        const PrepareRecord& rec, bool quiet);

}  // namespace sid
