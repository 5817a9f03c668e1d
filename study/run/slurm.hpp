#pragma once
// `pneumap run STUDY --slurm`: a study's sweep as a Slurm job array.
//
// Slurm schedules; pneumap only writes what it needs into
// <db folder>/<study>.slurm/:
//   cases.txt   the cases sent, one per array task: "<folder>\t<case key>"
//   array.sh    the job array (#SBATCH --array=0-(n-1)%N): task k runs
//               `pneumap run STUDY --case KEY --db shards/<folder>.sqlite`,
//               each case into a result shard of its own, since SQLite's
//               locking cannot be trusted on a network file system
//   merge.sh    the job that runs after the array (--dependency=afterany)
//               and merges the shards into the study's database
//   logs/       each task's output
//   shards/     the shards and, under shards/<study>/, the case folders
// and submits array.sh, then merge.sh depending on it.
//
// Submitting again first merges the shards already there (merging is
// idempotent), then sends only the cases missing, failed or stopped. A
// task stopped at its time limit (SIGTERM) is recorded stopped with a
// checkpoint in its folder; its next task goes on from it.

#include <string>
#include <vector>

#include "study/input/study_file.hpp"

namespace pneumap {

struct SlurmOptions {
  std::string db_path;      // the study's database ("" = results/<study>.sqlite)
  std::string partition;    // "" = the cluster's default
  std::string time_limit;   // each task's, HH:MM:SS or D-HH:MM:SS ("" = the partition's)
  int max_parallel = 0;     // the array's %N (0 = no limit)
  bool dry_run = false;     // write the scripts, print the commands, submit nothing
  std::string pneumap;      // the binary the tasks run ("" = this one)
};

// Why `time` is no Slurm time limit of the form HH:MM:SS or D-HH:MM:SS
// ("" when it is one, or empty).
std::string slurm_time_problem(const std::string& time);

struct SlurmPlan {
  std::string dir;                  // <db folder>/<study>.slurm, absolute
  std::vector<std::string> keys;    // the cases sent, array task k = keys[k]
  std::string array_script, merge_script;
  // The two submissions as shell lines (the second names the first's job
  // id as $array).
  std::vector<std::string> commands;
};

// Merges the shards there, records the study in its database and writes
// the scripts for the cases still to run (none: keys is empty, no scripts).
SlurmPlan plan_slurm(const Study& study, const SlurmOptions& options);

// plan_slurm, then sbatch (or, dry, the commands printed). Returns the exit
// code: 0 submitted or nothing to do, 1 sbatch failed.
int submit_to_slurm(const Study& study, const SlurmOptions& options);

// Merges each shard into the database at db_path (db merge); prints a line
// per shard unless quiet. Throws DatabaseError.
void merge_shards(const std::vector<std::string>& shards, const std::string& db_path, bool quiet);

}  // namespace pneumap
