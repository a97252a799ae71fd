#pragma once
// A running simulation's checkpoint written from where its state lives: the store's owned particles and the
// neighbour list's pair histories are read in place, so a checkpoint does not double the run's memory.
#include <mpi.h>

#include <string>

#include "engine/simulation.h"
#include "io/checkpoint.h"

namespace sid {

inline void write_simulation_checkpoint(const std::string& path, const Simulation& sim,
                                        const CheckpointMeta& meta, MPI_Comm comm) {
  const RestartState rest = sim.capture_contacts(false);
  const PairSource pairs = [&sim](const PairVisitor& visit) { sim.visit_pair_histories(visit); };
  write_checkpoint(path, CheckpointSource{sim.store(), sim.store().n_owned(), pairs, rest}, meta, comm);
}

}  // namespace sid
