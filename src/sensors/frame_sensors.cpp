#include "sensors/frame_sensors.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sid {

namespace {
bool force_free(const GrainState& g) {
  return g.f[0] == 0 && g.f[1] == 0 && g.f[2] == 0;
}
}  // namespace

void frame_to_store(const GrainFrame& f, ParticleStore& store, GrainContactSums& sums) {
  store = ParticleStore();
  store.reserve(f.grains.size());
  std::vector<std::int64_t> ids;
  ids.reserve(f.grains.size());
  for (const GrainState& g : f.grains) {
    const std::size_t i = store.add_owned(g.id, g.type - 1, g.radius, g.mass, g.x, g.v, Vec3::Zero());
    store.f[i] = g.f;
    ids.push_back(g.id);
  }
  sums.reset(store.n_owned());
  // Grains are sorted by id: an id's index by binary search.
  auto index_of = [&](std::int64_t id) -> std::size_t {
    const auto it = std::lower_bound(ids.begin(), ids.end(), id);
    if (it == ids.end() || *it != id)
      throw std::runtime_error("step " + std::to_string(f.timestep) + ": contact names grain " +
                               std::to_string(id) + ", not in the frame");
    return static_cast<std::size_t>(it - ids.begin());
  };
  for (const GrainContact& c : f.contacts) {
    const std::size_t k1 = index_of(c.id1), k2 = index_of(c.id2);
    // Two force-free grains (frozen: fix freeze zeroes the force) exert nothing on each other: sid's force
    // pass skips such pairs, LIGGGHTS lists the frozen raft's inner contacts. Neither counts, as in situ.
    if (force_free(f.grains[k1]) && force_free(f.grains[k2])) continue;
    for (const std::size_t k : {k1, k2}) {
      sums.overlap_sum[k] += c.delta;
      ++sums.contacts[k];
    }
  }
  for (std::size_t k = 0; k < f.grains.size(); ++k) {
    const GrainState& g = f.grains[k];
    const Vec3& v = g.v;
    const double m = g.mass;  // m v v in sample_sensors' order of operations
    const double kin[6] = {m * v[0] * v[0], m * v[1] * v[1], m * v[2] * v[2],
                           m * v[0] * v[1], m * v[0] * v[2], m * v[1] * v[2]};
    for (int a = 0; a < 6; ++a) sums.virial[k][a] = -g.stress[a] - kin[a];
  }
}

double frame_grain_line(const GrainFrame& f, double base_radius) {
  ParticleStore s;
  GrainContactSums unused;
  GrainFrame no_contacts = f;
  no_contacts.contacts.clear();
  frame_to_store(no_contacts, s, unused);
  return grain_line_from_cells(surface_cell_tops(s, f.lo[0], f.hi[0], f.lo[1], f.hi[1], 8.0 * base_radius));
}

double time_since_step(std::uint64_t step, std::uint64_t t0_step, double dt) {
  // The engine's time is step * dt and the reducer's origin another such product: stored, so that no
  // contraction into an FMA changes the last bit of their difference.
  const volatile double now = static_cast<double>(step) * dt;
  const volatile double origin = static_cast<double>(t0_step) * dt;
  return now - origin;
}

FrameSensors::FrameSensors(const GrainFrame& origin, const SensorSettings& set, double base_radius,
                           SensorQuanta q, std::uint64_t every, double dt)
    : set_(set), q_(q), width_(origin.hi[1] - origin.lo[1]) {
  geo_ = SensorGeometry(origin.lo[0], origin.hi[0], origin.lo[2], frame_grain_line(origin, base_radius),
                        sensor_pitch(set, base_radius));
  record_ = SensorRecord(geo_, set, base_radius, every, static_cast<double>(every) * dt);
}

void FrameSensors::add(const GrainFrame& f, double t) {
  ParticleStore s;
  GrainContactSums sums;
  frame_to_store(f, s, sums);
  record_.add(t, sample_sensors(s, sums, geo_, set_.rule, 0, geo_.columns(), width_, q_));
}

}  // namespace sid
