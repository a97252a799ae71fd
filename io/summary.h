#pragma once
// summary.json of a run directory (nlohmann::json).
#include <nlohmann/json.hpp>
#include <string>

namespace sid {
void write_json_atomic(const std::string& path, const nlohmann::json& j);
}
