#pragma once
// A stage of a command (fill, settle, a timed run; next the wave experiment): set up on entry, stepped by the
// Runner in blocks, asked after each whole block whether it is done. Its progress survives a stop signal
// through state() / restore(), so a stopped command resumes inside the stage bit for bit.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/simulation.h"

namespace sid {

class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  // Once, when the stage starts (not when a stopped command resumes inside it).
  virtual void enter(Simulation&) {}
  // Instead of enter() when a command resumes inside this stage: re-apply what a checkpoint does not hold.
  virtual void resume(Simulation&) {}
  // Length of the next block, asked at its start.
  virtual std::uint64_t block_steps(const Simulation&) const = 0;
  // After each whole block; collective: every rank calls it and gets the same answer.
  virtual bool done(Simulation&) = 0;
  // Once, after done() said yes.
  virtual void leave(Simulation&) {}
  // Steps still expected, `in_block` steps into the current block (the ETA; an estimate unless last_step()
  // is known).
  virtual double steps_left(std::uint64_t in_block) const = 0;
  // The step number the stage ends at when it is known in advance (a timed run), else 0.
  virtual std::uint64_t last_step() const { return 0; }
  // A short live reading for the progress line (e.g. the wave front), or empty.
  virtual std::string status() const { return {}; }
  // What the stage must remember across a stop (counters, interval numbers).
  virtual nlohmann::json state() const { return nlohmann::json::object(); }
  virtual void restore(const nlohmann::json&) {}
};

}  // namespace sid
