#pragma once
// Output from a decomposed run: every rank's owned particles gathered on rank 0, sorted by id, so files do
// not depend on the rank count.
#include "decomposition/communicator.h"
#include "io/liggghts_dump.h"
#include "sensors/diagnostics.h"

namespace sid {

// Rank 0 receives the whole frame (atoms sorted by id); other ranks get an empty one.
DumpFrame gather_frame(DumpFrame local, Communicator& comm);
// Sums (maxima for the overlap ratio) over ranks; the result is valid on every rank.
EnergyReport reduce_energy(const EnergyReport& local, Communicator& comm);

}  // namespace sid
