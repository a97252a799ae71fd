#pragma once
// Declaration of every configuration key: table, name, type, unit, default, meaning. Drives the strict
// parser and `sid schema`.
#include <string>
#include <vector>

namespace sid {

struct SchemaEntry {
  std::string table;  // "domain", "species" (array of tables), ...
  std::string key;
  std::string type;  // float, integer, bool, string, float[3], float[6], string[], integer[]
  std::string unit;
  std::string fallback;  // default as text, "required" or a description of the automatic value
  std::string meaning;
};

const std::vector<SchemaEntry>& config_schema();
const SchemaEntry* find_schema(const std::string& table, const std::string& key);
std::string schema_text();

}  // namespace sid
