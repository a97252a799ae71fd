#include "app/campaign_command.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "app/campaign_collect.h"
#include "app/campaign_estimate.h"
#include "app/campaign_setup.h"
#include "app/campaign_submit.h"
#include "app/campaign_task.h"
#include "app/serial_errors.h"
#include "io/campaign_file.h"
#include "io/config.h"

namespace sid {

namespace fs = std::filesystem;

namespace {

struct CampaignOptions {
  std::string file, dir, id, launcher = "local";
  bool local = false, dry = false;
  int cores = 1;
};

fs::path campaign_dir(const CampaignOptions& o, const CampaignSpec& spec) {
  return fs::absolute(o.dir.empty() ? fs::path(spec.name) : fs::path(o.dir));  // job scripts run elsewhere
}

void add_file_and_dir(CLI::App* c, CampaignOptions& o) {
  c->add_option("campaign", o.file, "campaign file (docs/campaigns.md)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("-d,--dir", o.dir, "campaign directory (default: ./<campaign name>)");
}

}  // namespace

int campaign_main(int argc, char** argv) {
  CLI::App app{"sid campaign: sweeps of impact runs on shared beds, locally or as Slurm job arrays"};
  app.name("sid campaign");
  app.require_subcommand(1);
  CampaignOptions o;
  CLI::App* plan =
      app.add_subcommand("plan", "expand the runs into the directory; print beds, runs and costs");
  add_file_and_dir(plan, o);
  CLI::App* submit = app.add_subcommand("submit", "do what is not done: skip done tasks, resume cut ones");
  add_file_and_dir(submit, o);
  submit->add_flag("--local", o.local, "run here instead of submitting to Slurm");
  submit->add_option("-j,--jobs", o.cores, "with --local: cores to keep busy (tasks x ranks)")
      ->check(CLI::PositiveNumber);
  submit->add_flag("--dry-run", o.dry, "Slurm: write the scripts and print the sbatch lines, submit nothing");
  CLI::App* status = app.add_subcommand("status", "state of every bed and run, with the reason of a failure");
  status->add_option("dir", o.dir, "campaign directory")->required()->check(CLI::ExistingDirectory);
  CLI::App* collect = app.add_subcommand("collect", "the runs' summaries into results.csv and results.json");
  collect->add_option("dir", o.dir, "campaign directory")->required()->check(CLI::ExistingDirectory);
  CLI::App* task =
      app.add_subcommand("task", "one bed or run (what the executors start; not needed by hand)");
  task->add_option("dir", o.dir, "campaign directory")->required()->check(CLI::ExistingDirectory);
  task->add_option("id", o.id, "bed or run id")->required();
  task->add_option("--launcher", o.launcher, "local (mpirun above 1 rank) or srun")
      ->check(CLI::IsMember({"local", "srun"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return run_serial_command("sid campaign", [&] {
    if (*plan || *submit) {
      const CampaignSpec spec = load_campaign(o.file);
      const fs::path dir = campaign_dir(o, spec);
      const nlohmann::json j = materialize_campaign(spec, dir);
      if (*plan) {
        print_plan(j, dir, spec.rate, std::cout);
        return 0;
      }
      return o.local ? submit_local(dir, o.cores) : submit_slurm(dir, o.dry);
    }
    const fs::path dir = fs::absolute(o.dir);
    if (*status) return campaign_status(dir, std::cout) ? 1 : 0;
    if (*collect) return collect_campaign(dir, std::cout) > 0 ? 0 : 1;
    return run_campaign_task(dir, o.id, o.launcher);
  });
}

}  // namespace sid
