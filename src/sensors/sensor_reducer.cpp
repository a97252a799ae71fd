#include "sensors/sensor_reducer.h"

#include <algorithm>
#include <cmath>

namespace sid {

std::uint64_t sensor_sampling_steps(double pitch, double wave_speed, double dt) {
  const double crossing = pitch / std::max(wave_speed, 1e-12);
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::floor(crossing / 10.0 / dt)));
}

SensorReducer::SensorReducer(const Simulation& sim, const SensorSettings& set, double base_radius,
                             double wave_speed, SensorQuanta quanta, double grain_line)
    : set_(set), base_r_(base_radius), q_(quanta) {
  const Domain& d = sim.settings().domain;
  width_ = d.length(1);
  const double pitch = sensor_pitch(set, base_radius);
  // The grain line: surface cells of 8 R (the authors' 1 cm at R = 1.25 mm), their tops reduced over ranks.
  Communicator& cm = sim.exchange().comm();
  if (std::isnan(grain_line)) {
    std::vector<double> tops =
        surface_cell_tops(sim.store(), d.lo[0], d.hi[0], d.lo[1], d.hi[1], 8.0 * base_radius);
    cm.max(tops);
    grain_line = grain_line_from_cells(tops);
  }
  geo_ = SensorGeometry(d.lo[0], d.hi[0], d.lo[2], grain_line, pitch);
  every_ = set.every > 0 ? set.every : sensor_sampling_steps(pitch, wave_speed, sim.settings().dt);
  root_ = cm.rank() == 0;
  SensorSettings with_paper = set;
  with_paper.paper_interval_s = paper_output_interval(set, pitch, wave_speed);
  record_ =
      SensorRecord(geo_, with_paper, base_radius, every_, every_ * sim.settings().dt);  // rank 0 feeds it
  t0_ = sim.counters().time;
}

void SensorReducer::accumulate(const ParticleStore& p, const std::vector<ContactRecord>& records) {
  sums_.reset(p.n_owned());
  for (const ContactRecord& c : records) {
    if (c.j < 0) continue;  // walls: not particle-particle contacts (the authors' dump local has none)
    // Each owned side takes its half of the pair virial, (x_i - x_j) (x) F_i, the same for both sides.
    const Vec3& b = c.branch;
    const Vec3& f = c.force_i;
    const double v[6] = {b[0] * f[0], b[1] * f[1], b[2] * f[2], b[0] * f[1], b[0] * f[2], b[1] * f[2]};
    for (const std::int32_t k : {c.i, c.j}) {
      if (static_cast<std::size_t>(k) >= p.n_owned()) continue;
      sums_.overlap_sum[k] += c.overlap;
      ++sums_.contacts[k];
      for (int a = 0; a < 6; ++a) sums_.virial[k][a] += 0.5 * v[a];
    }
  }
}

void SensorReducer::attach(Simulation& sim, bool sample_start) {
  if (sample_start) {
    // The t = 0 reading (delta_0 at rest, the baseline F0): the contacts of the state as it stands, as the
    // decks' first dump at the setup of the impact run. Needs the lists of a finished setup.
    accumulate(sim.store(), sim.contacts_now());
    sample(sim);
  }
  sim.add_contact_observer(every_, [this](const Simulation& s, const std::vector<ContactRecord>& records) {
    accumulate(s.store(), records);
  });
  sim.add_after_step([this](const Simulation& s) {
    if (s.counters().step % every_ == 0) sample(s);
  });
}

void SensorReducer::sample(const Simulation& sim) {
  DomainExchange& ex = sim.exchange();
  Communicator& cm = ex.comm();
  const std::vector<double> faces = ex.slab_faces();
  const int rank = cm.rank();
  // This rank's whole columns: the slab faces sit on column edges.
  auto column_at = [&](double x) {
    return static_cast<int>(std::llround((x - geo_.x_edge(0)) / geo_.pitch()));
  };
  const int c_begin = std::clamp(column_at(faces[rank]), 0, geo_.columns());
  const int c_end =
      rank + 1 == cm.size() ? geo_.columns() : std::clamp(column_at(faces[rank + 1]), 0, geo_.columns());
  if (sums_.contacts.size() != sim.store().n_owned()) sums_.reset(sim.store().n_owned());
  const std::vector<SensorSample> mine =
      sample_sensors(sim.store(), sums_, geo_, set_.rule, c_begin, c_end, width_, q_);
  const std::vector<SensorSample> all = cm.gather(mine);  // rank order = column order
  if (!root_) return;
  record_.add(sim.counters().time - t0_, all);
}

void SensorReducer::finish() {
  record_.finish();
}

nlohmann::json SensorReducer::state() const {
  return {{"t0", t0_},
          {"grain_line_m", geo_.grain_line()},
          {"detectors", root_ ? record_.state() : nlohmann::json::array()},
          {"series", root_ ? record_.series_state() : nlohmann::json::array()}};
}

void SensorReducer::restore(const nlohmann::json& j) {
  t0_ = j.at("t0").get<double>();
  if (!root_) return;
  record_.restore(j.at("detectors"));
  if (j.contains("series")) record_.restore_series(j.at("series"));
}

}  // namespace sid
