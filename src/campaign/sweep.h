#pragma once
// A campaign's swept keys: blocks of lists combined as products and zips, expanded into run points. Pure:
// keys are dotted config paths ("impact.v0", "species.0.youngs_modulus"), values their TOML text ("10").
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sid {

struct SweepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Assignment {
  std::string key;    // dotted path into a sid config; a number indexes an array of tables ([[species]])
  std::string value;  // TOML text of the value
  bool operator==(const Assignment&) const = default;
};
using RunPoint = std::vector<Assignment>;

using KeyValues = std::pair<std::string, std::vector<std::string>>;
// One [[sweep]]: every combination of its product lists times the zipped lists taken in step.
struct SweepBlock {
  std::vector<KeyValues> product;
  std::vector<KeyValues> zip;  // all the same length
  int line = 0;                // where it is declared (errors)
};

// The runs of all blocks, block after block; within a block the first product key varies slowest, then the
// zip. No blocks: one run with the base config as it is. A zip of unequal lengths or an empty list throws.
std::vector<RunPoint> expand_sweeps(const std::vector<SweepBlock>& blocks);
// The block (0, 1, ...) each run of expand_sweeps comes from; {-1} for the base run without blocks.
std::vector<int> sweep_block_of_runs(const std::vector<SweepBlock>& blocks);

// What a swept key changes: only the impact run, the material (the run, and the bed it is settled with),
// or the bed's making (a new pour: [prepare] keys and the grain radius).
enum class KeyRole { kRun, kMaterial, kPour };
KeyRole key_role(const std::string& key);

// "species.0.youngs_modulus" -> {"species", "0", "youngs_modulus"}.
std::vector<std::string> split_key(const std::string& key);

}  // namespace sid
