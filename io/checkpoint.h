#pragma once
// Restart checkpoints in parallel HDF5: the full RestartState (particles, positions at the last build, every
// contact history, counters) plus the configuration, RNG state and free-form metadata.
//
// Safety: written collectively to PATH.tmp and renamed by rank 0 once closed; every dataset is chunked with
// the Fletcher32 checksum filter; the root attribute `complete` = 1 is written last. A file that is not
// HDF5, is truncated, lacks `complete`, or fails a checksum is refused with CheckpointError. Files do not
// depend on the rank count: any rank count can read any checkpoint (docs/checkpoints.md).
#include <mpi.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/restart_state.h"

namespace sid {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CheckpointMeta {
  std::string config_text;  // the effective configuration (TOML)
  std::string rng_state;    // textual std::mt19937_64 state of the run's generator ("" = none in use)
  std::string extra_json;   // e.g. the preparation stage
};

// What a checkpoint holds, from where it lives: the particles are the first `n_owned` of `particles` (the
// kCheckpoint fields; a store holds its owned particles first), the pair histories come from `pairs` (one
// pass per column, none held whole), movers, box and counters from `rest` (its particles and pairs unread).
// Nothing is copied whole: a checkpoint of a 589k-grain bed costs one column of its pairs in memory.
struct CheckpointSource {
  const ParticleFields& particles;
  std::size_t n_owned;
  PairSource pairs;
  const RestartState& rest;
};
// Collective.
void write_checkpoint(const std::string& path, const CheckpointSource& src, const CheckpointMeta& meta,
                      MPI_Comm comm);
// Collective; every rank reads the whole state (restore() keeps its part). Throws CheckpointError.
RestartState read_checkpoint(const std::string& path, MPI_Comm comm, CheckpointMeta* meta = nullptr);
// Cheap validation (opens the file, checks `complete` and the format version; no checksum pass).
// Returns an empty string when acceptable, else the reason.
std::string checkpoint_problem(const std::string& path);
// The checkpoints of a run directory (DIR/checkpoints/step_*.h5), newest first.
std::vector<std::string> list_checkpoints(const std::string& run_dir);

}  // namespace sid
