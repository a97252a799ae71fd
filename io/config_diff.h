#pragma once
// The differences between two configuration texts (TOML), key by key: what a resume compares between a run
// directory's config.toml and the checkpoint's own copy of the configuration it ran with.
#include <string>
#include <vector>

namespace sid {

struct ConfigChange {
  std::string key;     // "table.key", "species[1].density"
  std::string before;  // TOML value text, "(absent)" when the key is not there
  std::string after;
};

// Throws std::invalid_argument when a text does not parse.
std::vector<ConfigChange> diff_config_text(const std::string& before, const std::string& after);

}  // namespace sid
