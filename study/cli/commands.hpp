#pragma once
// The commands of `pneumap` (docs/cli.md), one file each. Each adds its
// subcommand and options to the application and, when the user names it,
// leaves in `action` what running it means; main() runs that and turns
// the errors every command shares into exit codes.

#include <functional>

#include <CLI/CLI.hpp>

namespace pneumap::cli {

// Exit codes (docs/cli.md): 0 done, 2 bad input, 3 numerically unstable, 1 anything else.
inline constexpr int exit_done = 0, exit_other = 1, exit_bad_input = 2, exit_unstable = 3;

using Action = std::function<int()>;

void add_sim(CLI::App& app, Action& action);
void add_check(CLI::App& app, Action& action);
void add_run(CLI::App& app, Action& action);
void add_classify(CLI::App& app, Action& action);
void add_report(CLI::App& app, Action& action);
void add_query(CLI::App& app, Action& action);
void add_db(CLI::App& app, Action& action);

}  // namespace pneumap::cli
