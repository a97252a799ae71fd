#include "app/run_directory.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/config.h"

namespace sid {

namespace fs = std::filesystem;

namespace {

// What `sid run` writes into its directory (the final dump's name is a key: the earlier summary says it).
const std::vector<std::string> kRunEntries = {
    "config.toml", "summary.json", "thermo.csv",    "trajectory.dump",
    "final.dump",  "sensors.h5",   "sensors.xdmf2", "checkpoints",
    "snapshots",   "post",         "post_computes"};

std::string earlier_final_dump(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("final_dump") || !j["final_dump"].is_string())
    return "";
  const std::string name = j["final_dump"].get<std::string>();
  // Only a plain file name of the directory: never follow a path out of it.
  return name.find('/') == std::string::npos && name != ".." ? name : "";
}

}  // namespace

std::vector<std::string> earlier_run_files(const fs::path& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return found;
  std::vector<std::string> names = kRunEntries;
  if (const std::string f = earlier_final_dump(dir); !f.empty()) names.push_back(f);
  for (const auto& n : names)
    if (fs::exists(dir / n, ec) && std::find(found.begin(), found.end(), n) == found.end())
      found.push_back(n);
  // Only a directory with a run's own record counts as a run (a bed directory with a final.dump does not).
  const bool is_run = std::any_of(found.begin(), found.end(), [](const std::string& n) {
    return n == "config.toml" || n == "summary.json" || n == "checkpoints";
  });
  return is_run ? found : std::vector<std::string>{};
}

void refuse_earlier_run(const fs::path& dir, bool overwrite, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string message;
  if (rank == 0 && !overwrite) {
    const auto files = earlier_run_files(dir);
    if (!files.empty()) {
      std::string list;
      for (const auto& f : files) list += (list.empty() ? "" : ", ") + f;
      message = dir.string() + " already holds a run (" + list + "); continue it with `sid run --resume " +
                dir.string() + "`, replace it with --overwrite, or give another directory with -o";
    }
  }
  int n = static_cast<int>(message.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, comm);
  message.resize(static_cast<std::size_t>(n));
  MPI_Bcast(message.data(), n, MPI_CHAR, 0, comm);
  if (!message.empty()) throw ConfigError(message);
}

void clear_earlier_run(const fs::path& dir) {
  for (const auto& f : earlier_run_files(dir)) fs::remove_all(dir / f);
  fs::create_directories(dir);
}

}  // namespace sid
