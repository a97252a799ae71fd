#include "app/post_dumps.h"

#include <stdexcept>

#include "io/config.h"

namespace sid {

PostDumps::PostDumps(std::filesystem::path dir, std::uint64_t every, PostAxes axes, Communicator& comm)
    : dir_(std::move(dir)), every_(every), axes_(axes), comm_(comm) {
  if (every_ == 0) throw ConfigError("[post] every must be > 0");
}

void PostDumps::schedule(Simulation& sim, Runner& runner, ImpactStage* impact) {
  // The force pass's contacts give stress/atom's pair part and the local dump; the write after the step
  // takes the end-of-step velocities (LIGGGHTS evaluates both computes at dump time, after the step).
  sim.add_contact_observer(every_, [this](const Simulation& s, const std::vector<ContactRecord>& records) {
    pending_ = step_contacts(s, records);
  });
  runner.every(every_, [this](Simulation& s) {
    write(s, pending_);
    pending_ = StepContacts{};
  });
  if (!impact) return;
  // The impact's start state, the time origin: the start sequence's one step is the next step taken (a
  // resumed run never calls on_start, so what its observer keeps is unused).
  sim.add_contact_observer_at(sim.counters().step + 1,
                              [this](const Simulation& s, const std::vector<ContactRecord>& records) {
                                origin_ = step_contacts(s, records);
                              });
  impact->on_start([this](Simulation& s) {
    // The contacts and overlaps of the state as it stands, as the sensors' t = 0 sample reads them (the strip
    // is kinematic now); stress/atom's pair part of the start step's own pass (rank-independent bits).
    origin_.contacts = step_contacts(s, s.contacts_now()).contacts;
    write(s, origin_);
    origin_ = StepContacts{};
  });
}

void PostDumps::write(const Simulation& sim, const StepContacts& contacts) {
  const GrainFrame mine = local_grain_frame(sim, contacts);
  GrainFrame all = mine;
  all.grains = comm_.gather(mine.grains);
  all.contacts = comm_.gather(mine.contacts);
  std::vector<MoverVirial> movers = comm_.gather(contacts.movers);
  if (comm_.rank() != 0) return;
  merge_frame(all, std::move(movers));
  write_post_pair(dir_.string(), all, axes_);
}

std::uint64_t post_dump_every(const PostSettings& p, const ImpactStage* impact) {
  if (p.every > 0) return p.every;
  const std::uint64_t e = impact ? impact->sensor_every() : 0;
  if (e == 0) throw ConfigError("[post] every: give it (no sensor grid to take it from)");
  return e;
}

}  // namespace sid
