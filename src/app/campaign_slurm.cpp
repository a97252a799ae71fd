// The Slurm executor of `sid campaign submit`: one sbatch array per stage (pour, resettle, impact) and a
// collect job, chained with afterany dependencies (a task checks its own bed, so a failed bed fails its runs
// with a reason instead of leaving them pending forever). Every array task runs `sid campaign task ...
// --launcher srun`; SIGUSR1 before the time limit goes to the job steps (sid itself), which checkpoint and
// exit 75, and the task requeues itself.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/campaign_layout.h"
#include "app/campaign_submit.h"
#include "io/config.h"
#include "io/summary.h"

namespace sid {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command; its stdout (stderr too) and exit code.
std::pair<std::string, int> capture(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return {"", -1};
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int rc = pclose(p);
  return {out, WIFEXITED(rc) ? WEXITSTATUS(rc) : 1};
}

struct Stage {
  std::string name;              // pour, resettle, impact
  std::vector<std::string> ids;  // its tasks, in array order
  std::string time;
};

std::string array_script(const nlohmann::json& plan, const fs::path& dir, const fs::path& sub,
                         const Stage& st) {
  const nlohmann::json& sl = plan["slurm"];
  std::ostringstream o;
  o << "#!/bin/bash\n# Written by sid campaign submit: stage " << st.name << " of campaign "
    << plan["name"].get<std::string>() << ", one array task per line of " << st.name << ".tasks.\n"
    << "#SBATCH --job-name=" << plan["name"].get<std::string>() << "-" << st.name << "\n"
    << "#SBATCH --array=0-" << st.ids.size() - 1 << "\n"
    << "#SBATCH --ntasks=" << plan["ranks"].get<int>() << "\n"
    << "#SBATCH --time=" << st.time << "\n"
    << "#SBATCH --signal=USR1@" << sl["signal_seconds"].get<int>() << "\n"
    << "#SBATCH --requeue\n#SBATCH --open-mode=append\n"
    << "#SBATCH --output=" << (sub / (st.name + "-%A_%a.out")).string() << "\n";
  if (!sl["partition"].get<std::string>().empty())
    o << "#SBATCH --partition=" << sl["partition"].get<std::string>() << "\n";
  if (!sl["account"].get<std::string>().empty())
    o << "#SBATCH --account=" << sl["account"].get<std::string>() << "\n";
  for (const auto& opt : sl["options"]) o << "#SBATCH " << opt.get<std::string>() << "\n";
  o << "ID=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << shell_quote((sub / (st.name + ".tasks")).string())
    << ")\n"
    << shell_quote(plan["sid"].get<std::string>()) << " campaign task " << shell_quote(dir.string())
    << " \"$ID\" --launcher srun\nrc=$?\n"
    << "if [ $rc -eq 75 ]; then\n  echo \"sid checkpointed $ID; requeueing job $SLURM_JOB_ID\"\n"
    << "  scontrol requeue \"$SLURM_JOB_ID\"\nfi\nexit $rc\n";
  return o.str();
}

// sbatch, held, with dependencies on `after` (job ids); returns the job id, or throws with sbatch's words.
std::string sbatch(const fs::path& script, const std::vector<std::string>& after, bool dry) {
  std::string cmd = "sbatch --parsable --hold";
  if (!after.empty()) {
    cmd += " --dependency=afterany";
    for (const std::string& j : after) cmd += ":" + j;
  }
  cmd.append(" ").append(shell_quote(script.string()));
  if (dry) {
    std::cout << "  " << cmd << "\n";
    return std::string("<").append(script.stem().string()).append(" job>");
  }
  const auto [out, rc] = capture(cmd);
  if (rc != 0) throw std::runtime_error("sbatch failed (" + std::to_string(rc) + "): " + out);
  return out.substr(0, out.find_first_of(";\n"));
}

}  // namespace

nlohmann::json slurm_queue() {
  const auto [out, rc] = capture("squeue --me -h -r -o '%i %T'");
  if (rc != 0) return nullptr;
  nlohmann::json q = nlohmann::json::object();
  std::istringstream in(out);
  std::string id, state;
  while (in >> id >> state) q[id] = state;
  return q;
}

int submit_slurm(const fs::path& dir, bool dry) {
  const nlohmann::json plan = read_campaign_json(dir);
  const nlohmann::json queue = slurm_queue();
  if (queue.is_null() && !dry)
    throw ConfigError("squeue does not answer: is this a Slurm cluster? (or --local)");
  Stage pour{"pour", {}, plan["slurm"]["prepare_time"]},
      resettle{"resettle", {}, plan["slurm"]["prepare_time"]}, impact{"impact", {}, plan["slurm"]["time"]};
  std::vector<std::string> in_flight_beds, in_flight;  // jobs submitted before and still queued or running
  int skipped = 0;
  for (const std::string& id : task_ids(plan)) {
    const TaskPaths t = task_paths(dir, id);
    const TaskView v = view_task(t, queue);
    if (next_action(v.state, t.has_checkpoint()) == TaskAction::kSkip) {
      ++skipped;
      const std::string job = v.record.value("slurm_job", "");
      if (v.state != TaskState::kDone && !job.empty()) (t.is_bed ? in_flight_beds : in_flight).push_back(job);
      continue;
    }
    bool resettled = false;
    for (const auto& b : plan["beds"])
      if (b["id"] == id) resettled = !b["parent"].is_null();
    (t.is_bed ? (resettled ? resettle : pour) : impact).ids.push_back(id);
  }
  int n = 0;
  while (fs::exists(dir / "slurm" / ("submit-" + std::to_string(n)))) ++n;
  const fs::path sub = fs::absolute(dir / "slurm" / ("submit-" + std::to_string(n)));
  fs::create_directories(sub);
  std::cout << "sid campaign: " << skipped << " task(s) done or in flight; submitting " << pour.ids.size()
            << " pour, " << resettle.ids.size() << " resettle, " << impact.ids.size() << " impact ("
            << sub.string() << ")\n";
  std::vector<std::string> beds = in_flight_beds, all = in_flight;
  all.insert(all.end(), in_flight_beds.begin(), in_flight_beds.end());
  nlohmann::json jobs = nlohmann::json::object();
  for (Stage* st : {&pour, &resettle, &impact}) {
    if (st->ids.empty()) continue;
    std::ofstream(sub / (st->name + ".tasks")) << [&] {
      std::string s;
      for (const std::string& id : st->ids) s += id + "\n";
      return s;
    }();
    std::ofstream(sub / (st->name + ".sh")) << array_script(plan, fs::absolute(dir), sub, *st);
    const std::vector<std::string> after = st == &pour ? in_flight_beds : beds;
    const std::string job = sbatch(sub / (st->name + ".sh"), after, dry);
    jobs[st->name] = job;
    if (st != &impact) beds.push_back(job);
    all.push_back(job);
    for (std::size_t k = 0; k < st->ids.size() && !dry;
         ++k) {  // queued, so that status and a resubmit see it
      const TaskPaths t = task_paths(dir, st->ids[k]);
      nlohmann::json rec = read_task_record(t);
      rec.update({{"state", "queued"}, {"slurm_job", job + "_" + std::to_string(k)}});
      write_task_record(t, rec);
    }
  }
  std::ofstream(sub / "collect.sh") << "#!/bin/bash\n#SBATCH --job-name=" << plan["name"].get<std::string>()
                                    << "-collect\n#SBATCH --ntasks=1\n#SBATCH --output="
                                    << (sub / "collect-%j.out").string() << "\n"
                                    << shell_quote(plan["sid"].get<std::string>()) << " campaign collect "
                                    << shell_quote(fs::absolute(dir).string()) << "\n";
  jobs["collect"] = sbatch(sub / "collect.sh", all, dry);
  if (!dry) {
    write_json_atomic((sub / "jobs.json").string(), jobs);
    // Held until now, so that no task can start (and record itself) before its "queued" record is written.
    std::string release = "scontrol release ";
    for (const auto& [stage, job] : jobs.items())
      release.append(release.back() == ' ' ? "" : ",").append(job.get<std::string>());
    if (const auto [out, rc] = capture(release); rc != 0)
      throw std::runtime_error("scontrol release failed (" + std::to_string(rc) + "): " + out);
  }
  std::cout << "sid campaign: jobs " << jobs.dump() << "\n";
  return 0;
}

}  // namespace sid
