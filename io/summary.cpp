#include "io/summary.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace sid {
void write_json_atomic(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream o(tmp);
    if (!o) throw std::runtime_error(path + ": cannot write");
    o << j.dump(2) << "\n";
    if (!o) throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": rename failed");
}
}  // namespace sid
