#pragma once
// `sid fit CAMPAIGN_DIR | results.json`: the paper's goodness-of-fit table for a campaign (docs/campaigns.md
// "fit"): per sweep C_1 of eq. 11, its r^2, the free power-law exponent of F_m against the swept value with
// its 95 % interval beside the one eq. 11 expects, and the runs left out with the reason.
#include <nlohmann/json.hpp>
#include <string>

#include "app/fit_inputs.h"

namespace sid {

// The table as JSON (the canonical form; text and CSV are rendered from it).
nlohmann::json fit_campaign(const FitInputs& in);
std::string fit_table_text(const nlohmann::json& fit);
std::string fit_table_csv(const nlohmann::json& fit);

// The command (no MPI): exit 0 with a table, 1 when no sweep could be fitted, 2 for bad input.
int fit_main(int argc, char** argv);

}  // namespace sid
