#pragma once
// summary.json of a run directory (nlohmann::json).
#include <string>

#include <nlohmann/json.hpp>

namespace sid {
void write_json_atomic(const std::string& path, const nlohmann::json& j);
}
