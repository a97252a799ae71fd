#pragma once
// H5MD 1.1 particle snapshots written with parallel HDF5 (collective writes, each rank its slice), plus an
// XDMF sidecar that ParaView reads. One file per snapshot, written under a temporary name and renamed.
#include <mpi.h>

#include <string>

#include "engine/simulation.h"

namespace sid {

// Writes `path` (e.g. snapshots/step_000100.h5) and `path` with extension .xdmf2. Collective over comm.
// Particles appear in rank order, each rank's sorted by id; `id` says which is which.
void write_h5md_snapshot(const std::string& path, const Simulation& sim, MPI_Comm comm,
                         const std::string& config_text);

}  // namespace sid
