// pneumap db merge SHARD... --into DB: result shards (each Slurm task's
// database, study/run/slurm.hpp) merged into one database. Idempotent: a
// shard merged twice changes nothing; a shard of another study or schema
// is refused (exit 2) before anything of it is written.
// pneumap db forget --db DB --study S [--case GLOB]: removes recorded
// cases (all of the study's, or those whose key matches GLOB), so that the
// next sweep runs them again.

#include <memory>
#include <string>
#include <vector>

#include <cstdio>

#include "db/database.hpp"
#include "study/cli/commands.hpp"
#include "study/run/slurm.hpp"

namespace pneumap::cli {
namespace {

struct ForgetArgs {
  std::string db, study, case_glob = "*";
};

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
  auto f = std::make_shared<ForgetArgs>();
  CLI::App* forget = db->add_subcommand("forget", "remove recorded cases of a study, so that they run again");
  forget->add_option("--db", f->db, "the database")->required()->check(CLI::ExistingFile);
  forget->add_option("--study", f->study, "the study's name")->required();
  forget->add_option("--case", f->case_glob, "only the cases whose key matches this GLOB (* ? [..])")
      ->default_str("*");
  forget->callback([f, &action] {
    action = [f] {
      Database d(f->db, Database::Mode::read_write);
      const auto id = d.study_id(f->study);
      if (!id) throw DatabaseError(f->db + " has no study '" + f->study + "'");
      const int n = d.forget_runs(*id, f->case_glob);
      std::fprintf(stderr, "%s: %d cases of %s forgotten (matching '%s'); the next run runs them again\n",
                   f->db.c_str(), n, f->study.c_str(), f->case_glob.c_str());
      return exit_done;
    };
  });
  merge->callback([m, &action] {
    action = [m] {
      merge_shards(m->shards, m->into, m->quiet);
      return exit_done;
    };
  });
}

}  // namespace pneumap::cli
