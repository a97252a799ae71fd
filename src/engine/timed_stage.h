#pragma once
// The stage of a plain run: step until a given step number (`sid run`, [run] steps).
#include <string>

#include "engine/stage.h"

namespace sid {

class TimedStage : public Stage {
 public:
  // From the simulation's current step to `last_step`.
  TimedStage(std::string name, const Simulation& sim, std::uint64_t last_step)
      : name_(std::move(name)), first_(sim.counters().step), last_(last_step) {}
  std::string name() const override { return name_; }
  std::uint64_t block_steps(const Simulation& sim) const override {
    return sim.counters().step < last_ ? last_ - sim.counters().step : 0;
  }
  bool done(Simulation& sim) override { return sim.counters().step >= last_; }
  double steps_left(std::uint64_t in_block) const override {
    return static_cast<double>(last_ - first_) - static_cast<double>(in_block);
  }
  std::uint64_t last_step() const override { return last_; }

 private:
  std::string name_;
  std::uint64_t first_, last_;
};

}  // namespace sid
