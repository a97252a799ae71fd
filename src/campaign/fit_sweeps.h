#pragma once
// Which runs of a campaign form one sweep for `sid fit`: the runs of one [[sweep]] block, split into the
// runs that share every swept value but one when the block is a product of several keys. Pure.
#include <string>
#include <vector>

#include "campaign/sweep.h"

namespace sid {

struct SweepRun {
  std::string id;
  int block = -1;  // its [[sweep]] block; -1: unknown (then all such runs are treated as one block)
  RunPoint point;  // its swept keys and their TOML text
};

struct SweepGroup {
  int block = -1;
  std::string key;                    // the swept key (the fit's abscissa)
  std::vector<std::string> covaried;  // keys zipped with it (their values change in step with it)
  RunPoint fixed;                     // the other swept keys of the block, the same in every run here
  std::vector<int> runs;              // indices into the runs given, in their order
};

// Keys whose values change in step (a zip) are one factor, named by its first key. A block with one factor
// is one sweep; with several, each factor gives one sweep per combination of the other factors' values
// that holds 2 or more of its values. A run that does not assign the key (the base's value) is not in it.
std::vector<SweepGroup> group_sweeps(const std::vector<SweepRun>& runs);

// "impact.v0 (+ species.0.youngs_modulus) at interaction.friction=0.5".
std::string sweep_label(const SweepGroup& g);

}  // namespace sid
