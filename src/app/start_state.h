#pragma once
// Where a command's particles come from, read before its Simulation exists (their box and radii size the
// decomposition): a checkpoint (a resumed run's newest readable one, or a prepared bed.h5), a LIGGGHTS data
// file or dump, or nothing (a [generate] table places them).
#include <mpi.h>

#include <array>
#include <string>
#include <vector>

#include "decomposition/domain_exchange.h"
#include "engine/restart_state.h"
#include "engine/simulation.h"
#include "io/checkpoint.h"
#include "io/config.h"
#include "io/liggghts_data.h"

namespace sid {

// What a command took from its bed (adopt_bed_geometry): the box on the axes the config does not size, the
// shape (periodic axes, walls) of a checkpoint's channel unless [domain] gives it, and the frozen floor raft.
struct BedGeometry {
  std::string source;  // the bed file ("" when the start is no bed)
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::array<bool, 3> box_taken = {false, false, false};
  bool shape_taken = false;
  std::vector<std::string>
      differs;               // the config's sizes that are not the bed's ("length 0.2 m, the bed's ...")
  std::int64_t frozen = -1;  // frozen grains of a checkpoint (-1: a data file records none)
};

struct StartState {
  std::string file;        // the bed file read ("" when none)
  std::string checkpoint;  // the checkpoint file the state comes from ("" when none)
  RestartState restart;
  CheckpointMeta meta;
  bool has_data = false;  // particles from a data file or dump
  DataFile data;
  double r_min = 0, r_max = 0;  // over the bed's grains (0 when nothing is read yet)
  BedGeometry geometry;         // set by adopt_bed_geometry
};

// Frees the particles of a start state once they are placed (the store holds them): every rank read the whole
// bed, a copy that would otherwise stay in memory for the run (meta, paths and geometry are kept).
inline void release_start_particles(StartState& st) {
  st.restart = RestartState{};
  st.data = DataFile{};
}

// A bed file by its kind: a checkpoint (.h5), a LIGGGHTS dump or a data file (dumps take the density of the
// k-th [[species]] for type k). Bad or mismatching files are ConfigErrors naming the file.
StartState read_bed_file(const std::string& path, const std::vector<Species>& species, MPI_Comm comm);

// A checkpoint file as a start state (a ConfigError when unreadable or its species are not all defined).
StartState read_checkpoint_start(const std::string& path, const std::vector<Species>& species, MPI_Comm comm);

// The one rule of every command that starts from a bed: the bed's box applies on each axis the config does
// not size, its channel shape (periodic axes, walls) unless [domain] gives one; sizes the config gives and
// the bed does not have are listed in st.geometry.differs (a new channel: the command decides). Records the
// frozen floor raft of a checkpoint.
void adopt_bed_geometry(RunConfig& cfg, StartState& st);
// One line: the bed's channel as the command took it ("0.09 x 0.015 x 0.06 m (72 R x 12 R x 48 R) from ...").
std::string describe_bed_geometry(const RunConfig& cfg, const BedGeometry& g);

// `sid run`'s start: the newest readable checkpoint of `resume_dir` (damaged ones are reported and skipped)
// when resuming, else [run] initial. The box of the bed applies where [domain] does not give one; a bed
// that starts a new run restarts its clock (its contact histories stay).
StartState read_run_start(RunConfig& cfg, const std::string& resume_dir, MPI_Comm comm);

// Puts the start state into `sim`, keeping this rank's slab: restores the checkpoint, adds the data file's
// particles, or runs the [generate] table (a ConfigError when it cannot place them all).
void place_run_start(Simulation& sim, const DomainExchange& ex, const StartState& st, const RunConfig& cfg);

}  // namespace sid
