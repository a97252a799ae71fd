#include "engine/runner.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <stdexcept>

#include "engine/format_duration.h"
#include "engine/stop_signal.h"

namespace sid {

namespace {

double now_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

}  // namespace

Runner::Runner(Simulation& sim, Communicator& comm, RunnerOptions opt) : sim_(sim), comm_(comm), opt_(opt) {}

void Runner::every(std::uint64_t every, std::function<void(Simulation&)> action) {
  if (every > 0) schedules_.push_back({every, std::move(action)});
}

Runner::Outcome Runner::run() {
  const double started = now_seconds();
  last_print_ = started;
  struct Clock {  // adds this call's stepping time (wall and this process's CPU) on every way out
    Runner& r;
    double t0;
    std::clock_t c0;
    ~Clock() {
      r.process_wall_ += now_seconds() - t0;
      r.process_cpu_ += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    }
  } clock{*this, started, std::clock()};
  for (; stage_ < stages_.size(); ++stage_) {
    Stage& st = *stages_[stage_];
    if (!entered_) st.enter(sim_);
    if (resumed_) st.resume(sim_);
    entered_ = true;
    resumed_ = false;
    for (;;) {
      if (block_ == 0) block_ = st.block_steps(sim_);
      // Work per step for the rate and the ETA; a block may remove grains (shave) only at its end.
      const double grains =
          static_cast<double>(comm_.sum_all(static_cast<std::int64_t>(sim_.store().n_owned())));
      while (in_block_ < block_) {
        sim_.step();
        ++in_block_, ++taken_;
        particle_steps_ += grains;
        const std::uint64_t step = sim_.counters().step;
        for (const Schedule& s : schedules_)
          if (step % s.every == 0) s.action(sim_);
        progress(st, grains, started);
        if (stop_requested(comm_, step)) return Outcome::kStopped;  // every rank at the same step
      }
      const bool empty = block_ == 0;
      block_ = in_block_ = 0;
      if (st.done(sim_)) break;
      if (empty) throw std::logic_error("stage " + st.name() + " asked for an empty block and is not done");
    }
    st.leave(sim_);
    entered_ = false;
  }
  return Outcome::kFinished;
}

void Runner::progress(const Stage& st, double grains, double started) {
  if (opt_.quiet) return;
  const double now = now_seconds();
  if (now - last_print_ < opt_.progress_seconds) return;
  last_print_ = now;
  const double elapsed = now - started;
  const double rate = elapsed > 0 ? particle_steps_ / elapsed : 0.0;  // this process's stepping
  const double left = st.steps_left(in_block_);  // below 0: the estimate ran out, the ETA is unknown
  const unsigned long long step = sim_.counters().step;
  char where[96];
  if (st.last_step() > 0)
    std::snprintf(where, sizeof where, "step %llu/%llu (%.1f %%)", step,
                  static_cast<unsigned long long>(st.last_step()), 100.0 * step / st.last_step());
  else
    std::snprintf(where, sizeof where, "step %llu", step);
  // The stage's name tells the stages of a command apart; a one-stage command's line starts with the step.
  const std::string label = stages_.size() > 1 ? st.name() + ": " : std::string();
  const std::string status = st.status();
  std::printf("%s%s  t = %.6g s  %.3g M particle-steps/s  %sETA %s  [%s]%s%s\n", label.c_str(), where,
              sim_.counters().time, rate / 1e6, st.last_step() > 0 ? "" : "stage ",
              hms(rate > 0 && left >= 0 ? left * grains / rate : -1.0).c_str(), sim_.timers().top(3).c_str(),
              status.empty() ? "" : "  ", status.c_str());
  std::fflush(stdout);
}

nlohmann::json Runner::state() const {
  nlohmann::json j = {{"stage", stage_ < stages_.size() ? stages_[stage_]->name() : std::string()},
                      {"stage_index", stage_},
                      {"entered", entered_},
                      {"block_steps", block_},
                      {"steps_in_block", in_block_},
                      {"wall_time_s", wall_seconds()}};
  nlohmann::json states = nlohmann::json::array();  // every stage's: the finished ones' counters are results
  for (const Stage* st : stages_) states.push_back(st->state());
  j["stage_states"] = states;
  return j;
}

void Runner::restore(const nlohmann::json& j) {
  try {
    stage_ = j.at("stage_index").get<std::size_t>();
    const bool finished = stage_ == stages_.size() && j.at("stage").get<std::string>().empty();
    if (!finished &&
        (stage_ >= stages_.size() || stages_[stage_]->name() != j.at("stage").get<std::string>()))
      throw std::invalid_argument("the checkpoint is in stage '" + j.at("stage").get<std::string>() +
                                  "', which this command does not have");
    entered_ = j.at("entered").get<bool>();
    block_ = j.at("block_steps").get<std::uint64_t>();
    in_block_ = j.at("steps_in_block").get<std::uint64_t>();
    wall_before_ = j.at("wall_time_s").get<double>();
    const nlohmann::json& states = j.at("stage_states");
    if (states.size() != stages_.size())
      throw std::invalid_argument("the checkpoint has another list of stages");
    for (std::size_t k = 0; k < stages_.size(); ++k) stages_[k]->restore(states[k]);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a runner state: ") + e.what());
  }
  resumed_ = entered_;
}

double Runner::wall_seconds() const {
  return wall_before_ + process_wall_;
}

}  // namespace sid
