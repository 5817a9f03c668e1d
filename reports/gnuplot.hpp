#pragma once
// Running gnuplot on a script a report wrote beside its data.

#include <optional>
#include <stdexcept>
#include <string>

namespace pneumap {

// gnuplot is missing: `pneumap report` says which package to install (exit 2).
struct GnuplotMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The gnuplot executable on PATH, if there is one.
std::optional<std::string> find_gnuplot();

// Runs `gnuplot SCRIPT` with `dir` as the working directory (scripts name
// their data and outputs relative to their own folder). Throws
// std::runtime_error with gnuplot's messages when it fails.
void run_gnuplot(const std::string& gnuplot, const std::string& dir, const std::string& script);

// A gnuplot single-quoted string ('' stands for ').
std::string gnuplot_quote(const std::string& s);

}  // namespace pneumap
