#pragma once
// `sid campaign plan`: the campaign file expanded into DIR (campaign.json, a config.toml per bed and run),
// and the table of what it will cost.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "io/campaign_file.h"

namespace sid {

// Writes DIR/campaign.json and every task's config.toml (unchanged files are left alone); refuses
// (ConfigError) when a task that already has outputs would get a different config. Returns campaign.json's
// content.
nlohmann::json materialize_campaign(const CampaignSpec& spec, const std::filesystem::path& dir);

// The beds and runs with their swept values, grains, steps, particle-steps, core-hours and disk; the rate is
// the campaign's, else the median of the measured done runs, else docs/performance.md's.
void print_plan(const nlohmann::json& plan, const std::filesystem::path& dir, double rate, std::ostream& os);

// This executable's path, for the job scripts and the local executor.
std::string sid_executable();

}  // namespace sid
