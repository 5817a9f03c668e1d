// pneumap query --db FILE [SQL] [--format csv|table|json]: read-only SQL;
// without SQL, a table of runs and labels.

#include <cstdio>
#include <memory>
#include <string>

#include "db/database.hpp"
#include "study/cli/commands.hpp"
#include "study/output/query_output.hpp"

namespace pneumap::cli {
namespace {

struct QueryArgs {
  std::string db, sql, format = "csv";
};

int run_query(const QueryArgs& a) {
  const QueryFormat f = a.format == "table"  ? QueryFormat::table
                        : a.format == "json" ? QueryFormat::json
                                             : QueryFormat::csv;
  Database db(a.db, Database::Mode::read_only);
  const QueryResult r = a.sql.empty() ? db.runs_overview() : db.query(a.sql);
  std::fputs(format_query(r, f).c_str(), stdout);
  return exit_done;
}

}  // namespace

void add_query(CLI::App& app, Action& action) {
  auto a = std::make_shared<QueryArgs>();
  CLI::App* query = app.add_subcommand("query", "read-only SQL against a result database; CSV on stdout");
  query->add_option("--db", a->db, "the database")->required();
  query->add_option("sql", a->sql, "SQL (default: a table of runs and labels)");
  query->add_option("--format", a->format, "csv | table | json")->check(CLI::IsMember({"csv", "table", "json"}));
  query->callback([a, &action] { action = [a] { return run_query(*a); }; });
}

}  // namespace pneumap::cli
