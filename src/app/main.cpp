// sid command-line front end.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "app/campaign_command.h"
#include "app/command_errors.h"
#include "app/fit_command.h"
#include "app/measure_command.h"
#include "app/packing_command.h"
#include "app/predict_command.h"
#include "app/prepare_command.h"
#include "app/report_command.h"
#include "app/run_command.h"
#include "io/config_schema.h"

int main(int argc, char** argv) {
  // The campaign manager starts MPI jobs and is none itself (app/campaign_command.h).
  if (argc > 1 && std::string(argv[1]) == "campaign") return sid::campaign_main(argc - 1, argv + 1);
  if (argc > 1 && std::string(argv[1]) == "fit") return sid::fit_main(argc - 1, argv + 1);
  if (argc > 1 && std::string(argv[1]) == "report") return sid::report_main(argc - 1, argv + 1);
  MPI_Init(&argc, &argv);
  CLI::App app{"sid: MPI-parallel soft-sphere DEM for granular solitary waves and surface dilation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sid 0.1.0");

  sid::RunOptions ro;
  CLI::App* run = app.add_subcommand("run", "run a simulation described by a TOML file");
  run->add_option("config", ro.config, "configuration file (see `sid schema`)")->check(CLI::ExistingFile);
  run->add_option("--resume", ro.resume,
                  "continue the run in this directory from its newest valid checkpoint (no config argument)")
      ->check(CLI::ExistingDirectory);
  run->add_option("--steps", ro.steps,
                  "total number of steps (overrides [run] steps; extends a resumed run)");
  run->add_option("-o,--output", ro.output_dir, "run directory (default: ./<config name>)");
  run->add_flag("-q,--quiet", ro.quiet, "no progress lines");
  run->add_flag("--overwrite", ro.overwrite,
                "replace an earlier run's files in the run directory (else a run there is refused)")
      ->excludes("--resume");
  run->add_flag("--accept-changes", ro.accept_changes,
                "with --resume: apply the changes made to RUN/config.toml since its checkpoint (recorded in "
                "summary.json); without it they are refused");

  CLI::App* schema =
      app.add_subcommand("schema", "print every configuration key with unit, default and meaning");

  sid::RunOptions eo;
  CLI::App* exp = app.add_subcommand(
      "export-liggghts",
      "write the initial state of a config as a LIGGGHTS data file + input deck (same bed)");
  exp->add_option("config", eo.config, "configuration file")->required()->check(CLI::ExistingFile);
  exp->add_option("-o,--output", eo.export_liggghts, "output directory")->required();

  sid::PrepareOptions pp;
  CLI::App* prepare = app.add_subcommand(
      "prepare", "fill, settle and shave a channel ([prepare] table), or resettle a bed with a new material");
  prepare->add_option("config", pp.config, "configuration file with a [prepare] table")
      ->required()
      ->check(CLI::ExistingFile);
  prepare->add_option("-o,--output", pp.output_dir, "output directory (default: ./<config name>)");
  prepare->add_flag("-q,--quiet", pp.quiet, "no progress lines");
  prepare->add_flag(
      "--resume", pp.resume,
      "continue a preparation stopped by SIGTERM/SIGUSR1 from its checkpoint in the output directory");

  sid::PredictOptions po;
  CLI::App* predict = sid::add_predict_subcommand(app, po);

  sid::PackingCommandOptions pko;
  CLI::App* packing = sid::add_packing_subcommand(app, pko);

  sid::MeasureOptions mo;
  CLI::App* measure = sid::add_measure_subcommand(app, mo);

  // Listed for --help; `sid campaign ...` is dispatched before MPI_Init above.
  app.add_subcommand("campaign", "sweeps of impact runs: plan, submit (--local or Slurm), status, collect")
      ->allow_extras();
  app.add_subcommand("fit", "eq. 11 fitted to a campaign's F_m: C_1, r^2 and exponents per sweep")
      ->allow_extras();

  int rc = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    rc = rank == 0 ? app.exit(e) : e.get_exit_code();  // rank 0 prints the message; 0 for --help, --version
    MPI_Finalize();
    return rc == 0 ? 0 : 2;  // a bad command line is bad input, like a bad config (README exit codes)
  }
  if (*schema) {
    std::cout << sid::schema_text();
  } else if (*prepare) {
    rc = sid::prepare_command(pp, MPI_COMM_WORLD);
  } else if (*measure) {
    rc = sid::on_rank_zero(MPI_COMM_WORLD, [&] { return sid::measure_command(mo); });
  } else if (*packing) {
    rc = sid::packing_command(pko);
  } else if (*predict) {
    rc = sid::on_rank_zero(MPI_COMM_WORLD, [&] { return sid::predict_command(po); });
  } else if (*exp) {
    rc = sid::run_command(eo, MPI_COMM_WORLD);
  } else if (*run) {
    if (ro.config.empty() == ro.resume.empty()) {
      int rank = 0;
      MPI_Comm_rank(MPI_COMM_WORLD, &rank);
      if (rank == 0) std::cerr << "sid run: give either a configuration file or --resume DIR\n";
      rc = 2;
    } else {
      rc = sid::run_command(ro, MPI_COMM_WORLD);
    }
  }
  MPI_Finalize();
  return rc;
}
