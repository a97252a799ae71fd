#pragma once
// `sid run`'s side of the decks' dump pair ([post], io/post_dump.h): every `every` steps, and at the start of
// an impact (the time origin `sid measure` needs), every rank's grains and contacts are gathered on rank 0,
// sorted by id and written, so the files do not depend on the rank count. Files are per step: a resumed run
// simply continues writing them.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "channel/impact_stage.h"
#include "decomposition/communicator.h"
#include "engine/runner.h"
#include "engine/simulation.h"
#include "io/post_dump.h"
#include "sensors/grain_frame.h"

namespace sid {

class PostDumps {
 public:
  // `every` > 0 (resolve [post] every = 0 with post_dump_every first).
  PostDumps(std::filesystem::path dir, std::uint64_t every, PostAxes axes, Communicator& comm);
  // The contact observer on `sim` and the writes on the runner's schedule; with an impact, the origin frame.
  void schedule(Simulation& sim, Runner& runner, ImpactStage* impact);
  std::uint64_t every() const { return every_; }

 private:
  void write(const Simulation& sim, const StepContacts& contacts);

  std::filesystem::path dir_;
  std::uint64_t every_;
  PostAxes axes_;
  Communicator& comm_;
  StepContacts pending_;  // of the step being completed (its force pass), written after the step
  StepContacts origin_;   // of the impact's start step
};

// [post] every, or the sensors' sampling interval when it is 0 (needs an impact with sensors).
std::uint64_t post_dump_every(const PostSettings& p, const ImpactStage* impact);

}  // namespace sid
