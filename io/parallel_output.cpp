#include "io/parallel_output.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace sid {

DumpFrame gather_frame(DumpFrame local, Communicator& comm) {
  // The frame is moved, not copied: a frame of 589k grains is 70 MB (one copy on one rank).
  if (comm.size() > 1) local.atoms = comm.gather(local.atoms);
  std::sort(local.atoms.begin(), local.atoms.end(),
            [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
  return local;
}

void append_gathered_dump(std::FILE* f, const Simulation& sim, Communicator& comm) {
  constexpr std::int64_t kRoundAtoms = 16384;  // about what rank 0 holds of a round when ids are dense
  const ParticleStore& s = sim.store();
  std::vector<std::uint32_t> order(s.n_owned());  // this rank's particles by id
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
  const std::int64_t total = comm.sum_all(static_cast<std::int64_t>(order.size()));
  if (f) append_dump_header(f, dump_header(sim), static_cast<std::size_t>(total));
  if (total == 0) return;
  // Rounds split [lowest id, highest id] evenly (ids are exact in a double up to 2^53).
  const double none = std::numeric_limits<double>::infinity();
  const auto lo = static_cast<std::int64_t>(comm.min_all(order.empty() ? none : s.id[order.front()]));
  const auto hi = static_cast<std::int64_t>(comm.max_all(order.empty() ? -none : s.id[order.back()]));
  const std::int64_t rounds = (total + kRoundAtoms - 1) / kRoundAtoms, span = (hi - lo) / rounds + 1;
  std::vector<DumpAtom> mine;
  std::size_t at = 0;
  for (std::int64_t r = 0; r < rounds; ++r) {
    const std::int64_t end = r + 1 == rounds ? hi + 1 : lo + (r + 1) * span;  // ids below it
    mine.clear();
    for (; at < order.size() && s.id[order[at]] < end; ++at) mine.push_back(dump_atom(s, order[at]));
    std::vector<DumpAtom> all = comm.size() > 1 ? comm.gather(mine) : std::move(mine);
    if (f) {
      std::sort(all.begin(), all.end(), [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
      append_dump_atoms(f, all);
    }
    if (comm.size() == 1) mine = std::move(all);  // its buffer serves the next round
  }
}

void write_gathered_dump(const std::string& path, const Simulation& sim, Communicator& comm) {
  const bool root = comm.rank() == 0;
  const std::string tmp = path + ".tmp";
  std::FILE* f = root ? std::fopen(tmp.c_str(), "w") : nullptr;
  // A file rank 0 cannot open still takes part in the rounds, so that the other ranks are not left waiting.
  append_gathered_dump(f, sim, comm);
  if (!root) return;
  if (!f) throw std::runtime_error(path + ": cannot write dump");
  if (std::fclose(f) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": dump write failed");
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
