#pragma once
// One runner for every command: steps a list of stages in order, runs the output schedules, prints progress
// with an ETA, and stops every rank at the same step boundary when a stop signal reached any of them. What a
// command writes (checkpoints, thermo, dumps) it registers as schedules; the runner knows no file format.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "decomposition/communicator.h"
#include "engine/simulation.h"
#include "engine/stage.h"

namespace sid {

struct RunnerOptions {
  bool quiet = false;            // no progress lines (every rank but the first is quiet anyway)
  double progress_seconds = 10;  // between progress lines
};

class Runner {
 public:
  Runner(Simulation& sim, Communicator& comm, RunnerOptions opt);
  // Stages run in the order added; the caller keeps them alive and reads their results afterwards.
  void add_stage(Stage& stage) { stages_.push_back(&stage); }
  // `action` runs after every step whose global step number is a multiple of `every` (output schedules).
  void every(std::uint64_t every, std::function<void(Simulation&)> action);

  enum class Outcome { kFinished, kStopped };
  // Runs the stages from where the runner stands. kStopped: a stop signal arrived; the simulation sits at a
  // step boundary, and state() says how to continue (write both into a checkpoint).
  Outcome run();

  // Where the runner stands inside its stages, and the stage's own state: a stop checkpoint stores it.
  nlohmann::json state() const;
  // Before run(): continue inside the stage `state` names (the Simulation restored from the same checkpoint).
  void restore(const nlohmann::json& state);

  bool finished() const { return stage_ >= stages_.size(); }  // every stage done
  double wall_seconds() const;                                // stepping time, including that before a resume
  double particle_steps() const { return particle_steps_; }   // stepped by this process
  double process_wall_seconds() const { return process_wall_; }
  // CPU seconds this process spent stepping: on a shared host, less sensitive to other tenants than the wall.
  double process_cpu_seconds() const { return process_cpu_; }
  std::uint64_t steps_taken() const { return taken_; }  // by this process

 private:
  void progress(const Stage& st, double grains, double started);

  Simulation& sim_;
  Communicator& comm_;
  RunnerOptions opt_;
  std::vector<Stage*> stages_;
  struct Schedule {
    std::uint64_t every;
    std::function<void(Simulation&)> action;
  };
  std::vector<Schedule> schedules_;
  std::size_t stage_ = 0;       // index of the current stage
  bool entered_ = false;        // its enter() ran (in this process or before the stop)
  bool resumed_ = false;        // restore() put the runner inside a stage
  std::uint64_t block_ = 0;     // length of the current block, 0 before it starts
  std::uint64_t in_block_ = 0;  // steps done in it
  std::uint64_t taken_ = 0;
  double particle_steps_ = 0, process_wall_ = 0, process_cpu_ = 0, wall_before_ = 0, last_print_ = 0;
};

}  // namespace sid
