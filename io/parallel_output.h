#pragma once
// Output from a decomposed run: every rank's owned particles gathered on rank 0, sorted by id, so files do
// not depend on the rank count.
#include <cstdio>
#include <string>

#include "decomposition/communicator.h"
#include "io/liggghts_dump.h"
#include "sensors/diagnostics.h"

namespace sid {

// Rank 0 receives the whole frame (atoms sorted by id); other ranks get an empty one.
DumpFrame gather_frame(DumpFrame local, Communicator& comm);
// The frame gather_frame(dump_frame(sim)) makes, appended to `f` on rank 0 (the other ranks pass nullptr)
// without holding it: in rounds of id ranges, each gathered, sorted and written before the next. A whole
// frame was 120 B per grain on rank 0 (70 MB at 589k grains), the largest item of a run's end. Collective.
void append_gathered_dump(std::FILE* f, const Simulation& sim, Communicator& comm);
// The same as a file of its own, written as PATH.tmp and renamed (rank 0). Collective.
void write_gathered_dump(const std::string& path, const Simulation& sim, Communicator& comm);
// Sums (maxima for the overlap ratio) over ranks; the result is valid on every rank.
EnergyReport reduce_energy(const EnergyReport& local, Communicator& comm);

}  // namespace sid
