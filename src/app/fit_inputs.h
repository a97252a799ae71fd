#pragma once
// What `sid fit` and `sid report` read of a campaign: per run its sweep block, swept values, state, the
// measured wavefront force of its summary and the material eq. 11 needs (summary.json `assessment.inputs`,
// else the run's config.toml), from a campaign directory or a collected results.json.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "campaign/sweep.h"

namespace sid {

// Which measured F_m: the authors' first-peak detector or the smoothed one (docs/measurements.md).
enum class ForcePick { kAuthors, kFiltered };
std::string force_key(ForcePick p);  // "sensors.region.F_m_N", "sensors.region.F_m_filtered_N"

struct FitRunData {
  std::string id, bed, state;
  int block = -1;  // [[sweep]] block, -1 when campaign.json predates the record
  RunPoint point;
  std::string left_out;        // why it cannot enter a fit (not done, no F_m, ...); empty when it can
  double f_sim = 0, f_sd = 0;  // measured region mean and spread [N]
  int f_sensors = 0;
  double f_model = 0;  // eq. 11 with C_1 = 1 for its material and v0 [N]
  double youngs_modulus = 0, density = 0, radius = 0, v0 = 0, poisson_ratio = 0;
  std::optional<double> phi0;  // the start's measured packing
  std::string preset;          // its bed's preset (compact, medium, loose) when the bed summary is there
};

struct FitInputs {
  std::string campaign, source;
  std::string force;          // the summary key of the measured F_m (its .mean)
  std::filesystem::path dir;  // the campaign directory
  std::vector<FitRunData> runs;
};

// A campaign directory (campaign.json and the runs' files) or a results.json of `sid campaign collect`
// (its directory's bed summaries and configs are used when present). Throws ConfigError when the path is
// neither.
FitInputs read_fit_inputs(const std::filesystem::path& path, ForcePick pick);

}  // namespace sid
