#include "io/parallel_output.h"

#include <algorithm>
#include <vector>

namespace sid {

DumpFrame gather_frame(DumpFrame local, Communicator& comm) {
  // The frame is moved, not copied: a frame of 589k grains is 70 MB (one copy on one rank).
  if (comm.size() > 1) local.atoms = comm.gather(local.atoms);
  std::sort(local.atoms.begin(), local.atoms.end(),
            [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
  return local;
}

EnergyReport reduce_energy(const EnergyReport& e, Communicator& comm) {
  double v[7] = {e.kinetic_translational, e.kinetic_rotational, e.elastic,    e.gravitational,
                 e.momentum[0],           e.momentum[1],        e.momentum[2]};
  comm.sum(std::span<double>(v, 7));
  EnergyReport r;
  r.kinetic_translational = v[0];
  r.kinetic_rotational = v[1];
  r.elastic = v[2];
  r.gravitational = v[3];
  r.momentum = Vec3(v[4], v[5], v[6]);
  r.max_overlap_ratio = comm.max_all(e.max_overlap_ratio);
  return r;
}

}  // namespace sid
