#include "study/run/slurm.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "db/database.hpp"
#include "study/run/runner.hpp"

namespace pneumap {
namespace {

namespace fs = std::filesystem;

// A word for the shell, in single quotes.
std::string shell_word(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The job name Slurm shows for the study's tasks and merge.
std::string job_name(const Study& study) { return "pneumap-" + study.name; }

void write_text(const fs::path& path, const std::string& text, bool executable) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path.string());
  f.close();
  if (executable)
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
}

// Runs a command; its standard output, and whether it exited 0.
std::pair<std::string, bool> capture(const std::string& command) {
  std::FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return {"cannot start: " + command, false};
  std::string out;
  std::array<char, 4096> buf;
  while (const std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int rc = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return {out, rc == 0};
}

std::vector<std::string> shards_in(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".sqlite") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::string slurm_time_problem(const std::string& t) {
  if (t.empty()) return "";
  static const std::regex form(R"(^(\d+-)?\d+:[0-5]\d:[0-5]\d$)");
  if (!std::regex_match(t, form)) return "'" + t + "' is not HH:MM:SS or D-HH:MM:SS";
  return "";
}

void merge_shards(const std::vector<std::string>& shards, const std::string& db_path, bool quiet) {
  if (const fs::path dir = fs::path(db_path).parent_path(); !dir.empty()) fs::create_directories(dir);
  Database db(db_path, Database::Mode::read_write);
  const fs::path into_dir = fs::absolute(db_path).parent_path();
  for (const std::string& shard : shards) {
    // The shard's case folders are named relative to its own folder: seen
    // from the database's folder they lie below this.
    const fs::path rel = fs::absolute(shard).parent_path().lexically_relative(into_dir);
    const std::string prefix = rel.empty() || rel == "." ? "" : rel.generic_string();
    const MergeReport r = db.merge_shard(shard, prefix);
    if (!quiet)
      std::fprintf(stderr, "%s: %s%d merged, %d already there, %d kept (finished later here)\n", shard.c_str(),
                   r.study.empty() ? "no study; " : (r.study + ": ").c_str(), r.merged, r.unchanged, r.kept_newer);
  }
}

SlurmPlan plan_slurm(const Study& study, const SlurmOptions& opt) {
  const std::string db_path = study_db_path(study, opt.db_path);
  if (const fs::path dir = fs::path(db_path).parent_path(); !dir.empty()) fs::create_directories(dir);
  SlurmPlan plan;
  const fs::path dir = fs::absolute(fs::path(db_path)).parent_path() / (study.name + ".slurm");
  plan.dir = dir.string();
  const fs::path shards = dir / "shards";
  fs::create_directories(shards);
  fs::create_directories(dir / "logs");

  // What the shards of earlier submissions hold counts as recorded.
  merge_shards(shards_in(shards), db_path, true);
  std::vector<std::pair<std::string, std::string>> statuses;
  {
    Database db(db_path, Database::Mode::read_write);
    const std::int64_t id = record_study(db, study);
    statuses = db.case_statuses(id);
  }
  std::set<std::string> to_run;
  for (const auto& [key, status] : statuses)
    if (status == "pending" || status == "failed" || status == "stopped") to_run.insert(key);
  // In the study's order, each case resolved into its folder before
  // anything is submitted.
  std::string cases;
  for (const StudyCase& c : study.cases)
    if (to_run.count(c.key)) {
      plan.keys.push_back(c.key);
      write_scene_file((shards / study.name / folder_of(c.key)).string(), c);
      cases += folder_of(c.key) + "\t" + c.key + "\n";
    }
  if (plan.keys.empty()) return plan;
  write_text(dir / "cases.txt", cases, false);

  const std::string binary = opt.pneumap.empty() ? fs::read_symlink("/proc/self/exe").string() : opt.pneumap;
  const std::string study_file = fs::absolute(study.file).string();
  const std::string db_abs = fs::absolute(db_path).string();
  const std::size_t n = plan.keys.size();
  std::string head = "#!/bin/bash\n";
  head += "# Written by pneumap run " + study.file + " --slurm (study " + study.name + ").\n";
  auto directive = [&](std::string& s, const std::string& d) { s += "#SBATCH " + d + "\n"; };

  std::string array = head;
  directive(array, "--job-name=" + job_name(study));
  directive(array, fmt::format("--array=0-{}{}", n - 1, opt.max_parallel > 0 ? fmt::format("%{}", opt.max_parallel) : ""));
  directive(array, "--ntasks=1");
  directive(array, "--cpus-per-task=1");
  directive(array, "--output=" + (dir / "logs" / "case_%A_%a.out").string());
  if (!opt.partition.empty()) directive(array, "--partition=" + opt.partition);
  if (!opt.time_limit.empty()) directive(array, "--time=" + opt.time_limit);
  array += "set -euo pipefail\n";
  array += "# Task k runs line k + 1 of cases.txt: the case's folder, a tab, its key.\n";
  array += "IFS=$'\\t' read -r folder key < <(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " +
           shell_word((dir / "cases.txt").string()) + ")\n";
  array += "# exec: the SIGTERM Slurm sends at the time limit reaches pneumap, which\n"
           "# records the case stopped with a checkpoint to go on from.\n";
  array += "exec " + shell_word(binary) + " run " + shell_word(study_file) + " --case \"$key\" --db " +
           shell_word(shards.string()) + "/\"$folder\".sqlite -j 1 --quiet\n";
  plan.array_script = (dir / "array.sh").string();
  write_text(plan.array_script, array, true);

  std::string merge = head;
  directive(merge, "--job-name=" + job_name(study) + "-merge");
  directive(merge, "--ntasks=1");
  directive(merge, "--output=" + (dir / "logs" / "merge_%j.out").string());
  if (!opt.partition.empty()) directive(merge, "--partition=" + opt.partition);
  merge += "set -euo pipefail\nshopt -s nullglob\n";
  merge += "shards=(" + shell_word(shards.string()) + "/*.sqlite)\n";
  merge += "if (( ${#shards[@]} == 0 )); then echo 'no shards to merge'; exit 0; fi\n";
  merge += "exec " + shell_word(binary) + " db merge \"${shards[@]}\" --into " + shell_word(db_abs) + "\n";
  plan.merge_script = (dir / "merge.sh").string();
  write_text(plan.merge_script, merge, true);

  plan.commands = {"array=$(sbatch --parsable " + shell_word(plan.array_script) + ")",
                   "sbatch --parsable --dependency=afterany:${array%%;*} " + shell_word(plan.merge_script)};
  return plan;
}

int submit_to_slurm(const Study& study, const SlurmOptions& opt) {
  if (!opt.dry_run) {
    // Cases of this study still queued or running would be sent twice.
    const auto [queued, ok] = capture("squeue -h -o %i -n " + shell_word(job_name(study)) + "," +
                                      shell_word(job_name(study) + "-merge"));
    if (!ok) {
      std::fprintf(stderr, "error: --slurm: squeue failed (is this a Slurm cluster?): %s\n", queued.c_str());
      return 1;
    }
    if (!queued.empty()) {
      std::fprintf(stderr,
                   "error: --slurm: jobs of study %s are still queued or running (%s); submit again when they "
                   "have ended, or scancel them\n",
                   study.name.c_str(), queued.c_str());
      return 1;
    }
  }
  const SlurmPlan plan = plan_slurm(study, opt);
  const std::string db_path = study_db_path(study, opt.db_path);
  if (plan.keys.empty()) {
    std::fprintf(stderr, "%s: every case is recorded in %s; nothing to submit\n", study.name.c_str(), db_path.c_str());
    return 0;
  }
  std::fprintf(stderr, "%s: %zu of %zu cases to run; scripts in %s\n", study.name.c_str(), plan.keys.size(),
               study.cases.size(), plan.dir.c_str());
  if (opt.dry_run) {
    for (const std::string& c : plan.commands) std::printf("%s\n", c.c_str());
    return 0;
  }
  const auto [array_out, array_ok] = capture("sbatch --parsable " + shell_word(plan.array_script));
  if (!array_ok) {
    std::fprintf(stderr, "error: sbatch %s failed: %s\n", plan.array_script.c_str(), array_out.c_str());
    return 1;
  }
  const std::string array_id = array_out.substr(0, array_out.find(';'));
  const auto [merge_out, merge_ok] =
      capture("sbatch --parsable --dependency=afterany:" + array_id + " " + shell_word(plan.merge_script));
  if (!merge_ok) {
    std::fprintf(stderr, "error: sbatch %s failed: %s (the array %s was submitted; merge by hand: pneumap db merge "
                 "%s/shards/*.sqlite --into %s)\n",
                 plan.merge_script.c_str(), merge_out.c_str(), array_id.c_str(), plan.dir.c_str(), db_path.c_str());
    return 1;
  }
  const std::string merge_id = merge_out.substr(0, merge_out.find(';'));
  std::printf("submitted: array job %s (%zu tasks), merge job %s after it, into %s\n", array_id.c_str(),
              plan.keys.size(), merge_id.c_str(), db_path.c_str());
  return 0;
}

}  // namespace pneumap
