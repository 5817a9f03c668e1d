#pragma once
// Running gnuplot on a script a report wrote beside its data.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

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

// A figure's data file of indexed blocks, each after a comment naming it,
// and the plot command that draws them by index (`plot` is empty until a
// block is added; a block without rows is left out).
struct PlotBlocks {
  PlotBlocks(std::string stem_, std::string header) : stem(std::move(stem_)), data(std::move(header)) {}

  std::string stem;  // the data file is STEM.dat
  std::string data;  // starts with the file's own comment line
  std::string plot;
  int blocks = 0;

  void add(const std::string& what, const std::string& rows, const std::string& clause);
};

}  // namespace pneumap
