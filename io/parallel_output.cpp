#include "io/parallel_output.h"

#include <algorithm>
#include <vector>

namespace sid {

DumpFrame gather_frame(const DumpFrame& local, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  DumpFrame all = local;
  all.atoms.clear();
  const int bytes = static_cast<int>(local.atoms.size() * sizeof(DumpAtom));
  std::vector<int> counts(size), displs(size, 0);
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  if (rank == 0) {
    for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
    all.atoms.resize((displs[size - 1] + counts[size - 1]) / sizeof(DumpAtom));
  }
  MPI_Gatherv(local.atoms.data(), bytes, MPI_BYTE, all.atoms.data(), counts.data(), displs.data(), MPI_BYTE,
              0, comm);
  std::sort(all.atoms.begin(), all.atoms.end(),
            [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
  return all;
}

EnergyReport reduce_energy(const EnergyReport& e, MPI_Comm comm) {
  double in[7] = {e.kinetic_translational, e.kinetic_rotational, e.elastic,    e.gravitational,
                  e.momentum[0],           e.momentum[1],        e.momentum[2]};
  double out[7];
  MPI_Allreduce(in, out, 7, MPI_DOUBLE, MPI_SUM, comm);
  EnergyReport r;
  r.kinetic_translational = out[0];
  r.kinetic_rotational = out[1];
  r.elastic = out[2];
  r.gravitational = out[3];
  r.momentum = Vec3(out[4], out[5], out[6]);
  MPI_Allreduce(&e.max_overlap_ratio, &r.max_overlap_ratio, 1, MPI_DOUBLE, MPI_MAX, comm);
  return r;
}

}  // namespace sid
