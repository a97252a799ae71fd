#pragma once
// The sensor grid as a distributed reducer: each rank sums its own whole columns (no message), every
// `every` steps the samples are gathered to rank 0 (one collective), where the per-sensor detectors run.
// The contact sums come from a contact observer of the force pass itself (no second evaluation).
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "decomposition/communicator.h"
#include "engine/simulation.h"
#include "sensors/sensor_grid.h"
#include "sensors/sensor_record.h"
#include "sensors/sensor_settings.h"

namespace sid {

// At least 10 samples while the front crosses one sensor at `wave_speed`.
std::uint64_t sensor_sampling_steps(double pitch, double wave_speed, double dt);

class SensorReducer {
 public:
  // The grid over the bed as it is now (the grain line is a collective over the surface cells), or with a
  // given grain line (a resumed run: the grid of the start).
  SensorReducer(const Simulation& sim, const SensorSettings& set, double base_radius, double wave_speed,
                SensorQuanta quanta, double grain_line = std::nan(""));
  // Registers the contact observer and the end-of-step sampling on `sim`; with sample_start, the state as
  // it stands now is the first sample (t = 0; `sim` must be set up).
  void attach(Simulation& sim, bool sample_start);
  // Ends the filtered detectors (rank 0).
  void finish();

  const SensorGeometry& geometry() const { return geo_; }
  std::uint64_t every() const { return every_; }
  bool root() const { return root_; }
  // What the grid recorded: filled on rank 0 only (the samples are gathered there).
  const SensorRecord& record() const { return record_; }
  // Fits and profiles (rank 0; empty elsewhere).
  nlohmann::json results() const { return root_ ? record_.results() : nlohmann::json(); }
  nlohmann::json state() const;  // the detectors, for a stop checkpoint (rank 0; empty elsewhere)
  void restore(const nlohmann::json& j);

 private:
  void sample(const Simulation& sim);
  void accumulate(const ParticleStore& p, const std::vector<ContactRecord>& records);

  SensorSettings set_;
  double base_r_, width_;
  SensorGeometry geo_;
  SensorRecord record_;
  SensorQuanta q_;
  std::uint64_t every_ = 1;
  double t0_ = 0;
  GrainContactSums sums_;
  bool root_ = false;
};

}  // namespace sid
