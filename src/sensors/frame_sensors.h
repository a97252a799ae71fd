#pragma once
// The sensor grid fed offline from a series of grain frames (`sid measure`): the same SensorRecord, grid
// rule and per-grain sums as the in-situ reducer, so the same samples give the same results. The first frame
// is the origin (the start of the impact, the decks' first dump): it sets the grain line and is the t = 0
// sample, as the in-situ grid is built and first sampled at the start.
#include <cstdint>

#include "core/particle_store.h"
#include "sensors/grain_frame.h"
#include "sensors/sensor_grid.h"
#include "sensors/sensor_record.h"

namespace sid {

// A frame as the reducer sees the end of a step: owned grains (x, v, f, radius, mass) and their contact
// sums, the pair virial W = -(stress/atom) - m v (x) v, the overlap sum and count from the contacts (those
// between two force-free, i.e. frozen, grains left out: sid's force pass never evaluates them).
void frame_to_store(const GrainFrame& f, ParticleStore& store, GrainContactSums& sums);

// The grain line of a frame, as SensorReducer's (8 R surface cells over the box).
double frame_grain_line(const GrainFrame& f, double base_radius);

// Seconds since the step t0_step, rounded as the in-situ grid has it: both step x dt, then the difference
// (each product rounded on its own, never fused into one multiply-add).
double time_since_step(std::uint64_t step, std::uint64_t t0_step, double dt);

class FrameSensors {
 public:
  // `every`: the steps between samples (of dt s), reported with the results.
  FrameSensors(const GrainFrame& origin, const SensorSettings& set, double base_radius, SensorQuanta q,
               std::uint64_t every, double dt);
  // One sample at t seconds since the origin.
  void add(const GrainFrame& f, double t);
  void finish() { record_.finish(); }
  const SensorRecord& record() const { return record_; }

 private:
  SensorSettings set_;
  SensorQuanta q_;
  double width_ = 0;
  SensorGeometry geo_;
  SensorRecord record_;
};

}  // namespace sid
