// pneumap db merge SHARD... --into DB: result shards (each Slurm task's
// database, study/run/slurm.hpp) merged into one database. Idempotent: a
// shard merged twice changes nothing; a shard of another study or schema
// is refused (exit 2) before anything of it is written.

#include <memory>
#include <string>
#include <vector>

#include "study/cli/commands.hpp"
#include "study/run/slurm.hpp"

namespace pneumap::cli {
namespace {

struct MergeArgs {
  std::vector<std::string> shards;
  std::string into;
  bool quiet = false;
};

}  // namespace

void add_db(CLI::App& app, Action& action) {
  CLI::App* db = app.add_subcommand("db", "work on result databases");
  db->require_subcommand(1);
  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge = db->add_subcommand("merge", "merge result shards of one study into a database; idempotent");
  merge->add_option("shards", m->shards, "shard databases (a Slurm task's each)")->required()->check(CLI::ExistingFile);
  merge->add_option("--into", m->into, "the database to merge into (created when missing)")->required();
  merge->add_flag("--quiet", m->quiet, "no line per shard");
  merge->callback([m, &action] {
    action = [m] {
      merge_shards(m->shards, m->into, m->quiet);
      return exit_done;
    };
  });
}

}  // namespace pneumap::cli
