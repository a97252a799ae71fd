#pragma once
// The campaign file (jobs/campaigns/*.toml, docs/campaigns.md): strict TOML like a run config; and the
// configs of its beds and runs, made from the base files with the swept values put in.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "campaign/campaign_plan.h"
#include "campaign/sweep.h"

namespace sid {

struct SlurmSettings {
  std::string partition, account;
  std::string time = "04:00:00";          // per impact run
  std::string prepare_time = "02:00:00";  // per bed
  int signal_seconds = 300;               // SIGUSR1 this long before the time limit -> checkpoint, requeue
  std::vector<std::string> options;       // more sbatch options, as given
};

struct CampaignSpec {
  std::string path;  // the campaign file
  std::string name;
  std::string run;  // base impact-run config, absolute
  std::string bed;  // base bed config (sid prepare), absolute
  int ranks = 1;    // MPI ranks per bed and per run
  Preparation preparation = Preparation::kResettle;
  double rate = 0;  // particle-steps/s per core for `plan`; 0: measured runs, else docs/performance.md's
  std::vector<SweepBlock> sweeps;
  SlurmSettings slurm;
  // [cadence]: output intervals in steps for the base run (run.dump_every, post.every, ...), scaled for each
  // run with its wave-crossing time: pitch / max(v0, c0) / dt (docs/campaigns.md).
  std::vector<std::pair<std::string, std::uint64_t>> cadence;
};

// The step-interval keys a [cadence] table may scale.
const std::vector<std::string>& cadence_keys();

// Throws ConfigError naming file:line for a syntax error, an unknown key or table, a wrong type, a swept key
// that is no configuration key (`sid schema`), or base files that do not exist.
CampaignSpec load_campaign(const std::string& path);

// The TOML text of `base` (a config file) with `assign` put in (dotted keys; a number indexes [[species]]),
// then `overrides` (the campaign's own: the bed of a run, the parent of a re-settled bed). Relative paths in
// [run] initial and [prepare] from are made absolute (the new file lives elsewhere).
std::string configured_toml(const std::string& base, const RunPoint& assign, const RunPoint& overrides);

// A test of whether an assignment sets a key to what the config file `base` already gives it (its own value,
// else the schema's default): numbers compare by value, gravity by |g|. For plan_campaign's bed sharing.
std::function<bool(const Assignment&)> base_value_test(const std::string& base);

// What `plan` needs from a config's text: the bed's size and preset, the run's steps, time step, limits.
struct ConfigFigures {
  double size_R[3] = {1600, 16, 160};
  double size_m[3] = {0, 0, 0};  // [domain] length, width, height when given (they win over size_R)
  std::string preset = "medium";
  double radius = 1.25e-3, g = 1.625, dt = 1e-6, v0 = 10, max_time = 0;
  double youngs_modulus = 5e6, poisson_ratio = 0.2, density = 2500;  // the first species
  double pitch = 0;                                                  // [sensors] pitch; 0: 4 R
  std::vector<double> radii, fractions;  // every species' radius; [prepare] fractions (empty: the first)
  std::uint64_t steps = 0, dump_every = 0, checkpoint_every = 0;
  int checkpoint_keep = 2;
  // The channel's length, width and height in metres.
  double channel(int axis) const { return size_m[axis] > 0 ? size_m[axis] : size_R[axis] * radius; }
};
ConfigFigures config_figures(const std::string& toml_text);

}  // namespace sid
