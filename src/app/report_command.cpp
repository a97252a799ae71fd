#include "app/report_command.h"

#include <spawn.h>
#include <sys/wait.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/campaign_collect.h"
#include "app/fit_command.h"
#include "app/serial_errors.h"
#include "io/config.h"
#include "io/summary.h"

extern char** environ;

namespace sid {

namespace fs = std::filesystem;

namespace {

// The plotting script: $SID_PLOT_DIR, else the source tree this sid was built from, else beside the binary
// (build/bin/sid -> tools/plot).
fs::path report_script() {
  const char* name = "campaign_report.py";
  if (const char* d = std::getenv("SID_PLOT_DIR")) return fs::path(d) / name;
  const fs::path built = fs::path(SID_SOURCE_DIR) / "tools" / "plot" / name;
  if (fs::exists(built)) return built;
  return fs::read_symlink("/proc/self/exe").parent_path() / ".." / ".." / "tools" / "plot" / name;
}

// Runs python3 (or $SID_PYTHON) on the script; its exit status, 127 when it could not start.
int run_script(const fs::path& script, const fs::path& dir, const fs::path& out) {
  const char* py = std::getenv("SID_PYTHON") ? std::getenv("SID_PYTHON") : "/usr/bin/python3";
  const std::string s = script.string(), d = dir.string(), o = out.string();
  std::vector<char*> args = {const_cast<char*>(py), const_cast<char*>(s.c_str()),
                             const_cast<char*>(d.c_str()), const_cast<char*>(o.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, py, nullptr, nullptr, args.data(), environ) != 0) return 127;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

}  // namespace

int report_main(int argc, char** argv) {
  CLI::App app{"sid report: a campaign's fit table, the paper's figures and one Markdown page"};
  app.name("sid report");
  std::string dir, out, force = "paper";
  app.add_option("campaign", dir, "campaign directory")->required()->check(CLI::ExistingDirectory);
  app.add_option("-o,--output", out, "where the page and figures go (default: CAMPAIGN/report)");
  app.add_option("--force", force,
                 "F_m: the paper's rule (its fits' number, default), or the DSW first-peak force of the "
                 "authors' detector or the smoothed one over the middle half")
      ->check(CLI::IsMember({"paper", "authors", "filtered"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return run_serial_command("sid report", [&] {
    const fs::path d = fs::absolute(dir), o = out.empty() ? d / "report" : fs::absolute(out);
    collect_campaign(d, std::cout);  // results.json: what the figures read
    const nlohmann::json fit = fit_campaign(read_fit_inputs(d, force_pick(force)));
    fs::create_directories(o);
    write_json_atomic((o / "fit.json").string(), fit);
    write_text(o / "fit.csv", fit_table_csv(fit));
    const std::string table = fit_table_text(fit);
    write_text(o / "fit.txt", table);
    std::cout << table;
    const fs::path script = report_script();
    if (!fs::exists(script)) {
      std::cerr << "sid report: error: the plotting script " << script.string()
                << " is missing (set SID_PLOT_DIR to sid's tools/plot)\n";
      return 1;
    }
    std::cout.flush();  // before the script writes to the same stdout
    const int rc = run_script(script, d, o);
    if (rc != 0) {
      std::cerr << "sid report: error: " << script.string() << " exited " << rc
                << (rc == 127 ? " (no python3: tools/install-deps installs it with matplotlib, numpy, h5py)"
                              : "")
                << "\n";
      return 1;
    }
    std::cout << "sid report: " << (o / "report.md").string() << "\n";
    return 0;
  });
}

}  // namespace sid
