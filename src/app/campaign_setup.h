#pragma once
// `sid campaign plan`: the campaign file expanded into DIR (campaign.json, a config.toml per bed and run),
// and the table of what it will cost.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/campaign_file.h"

namespace sid {

// Writes DIR/campaign.json and every task's config.toml (unchanged files are left alone), each run with its
// [cadence] intervals scaled from the base run by its wave-crossing time (campaign_estimate.h); refuses
// (ConfigError) when a task that already has outputs would get a different config. Returns campaign.json's
// content.
nlohmann::json materialize_campaign(const CampaignSpec& spec, const std::filesystem::path& dir);

// This executable's path, for the job scripts and the local executor.
std::string sid_executable();

}  // namespace sid
