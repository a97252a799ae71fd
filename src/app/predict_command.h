#pragma once
// `sid predict`: the paper's closed-form predictions (src/theory) for one parameter set, a sweep, or the
// paper's own tables recomputed. Pure computation: no MPI, no files.
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace sid {

struct PredictOptions {
  std::vector<std::string> sets;    // NAME=VALUE
  std::vector<std::string> sweeps;  // NAME=v1,v2,...
  std::string format = "table";     // table | json | csv
  std::string paper_table;          // loft-depth | timestep | sound-speed, or empty
};

// Registers the subcommand on app; opt receives the parsed options.
CLI::App* add_predict_subcommand(CLI::App& app, PredictOptions& opt);

// Runs it: prints to stdout, reports bad input on stderr. Returns the process exit code (0 ok, 2 bad input).
int predict_command(const PredictOptions& opt);

}  // namespace sid
