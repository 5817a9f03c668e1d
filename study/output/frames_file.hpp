#pragma once
// Reading frames.csv (docs/cli.md): header t,id,x,y,vx,vy,omega (extra
// columns allowed), one row per particle per frame, frames in time order.
// Problems are collected as InputErrors naming the file and line.

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "engine/params.hpp"
#include "study/input/scene_file.hpp"

namespace pneumap {

struct FrameRow {
  ParticleInit p;
  long long id = 0;
  int line = 0;
};

// One frame: the rows that share a time.
struct FrameRows {
  double t = 0;
  std::vector<FrameRow> rows;
};

// Reads a frames.csv one frame at a time.
class FramesCsvReader {
 public:
  // An unreadable file or a bad header is recorded in errors() at once.
  explicit FramesCsvReader(std::string path);
  // The next frame; false at the end of the file (or after a bad header).
  // Bad rows are left out and recorded; so is a time that goes backwards.
  bool next(FrameRows& frame);
  const std::vector<InputError>& errors() const { return errors_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::vector<InputError> errors_;
  std::vector<std::size_t> columns_;  // where t,id,x,y,vx,vy,omega are in a row
  std::size_t fields_ = 0;
  int line_ = 1;
  std::size_t bad_rows_ = 0;
  bool ok_ = false;
  std::optional<std::pair<double, FrameRow>> pending_;  // the first row of the next frame
  double last_t_ = 0;
  bool any_row_ = false;
  void bad_row(int line, std::string message);
};

// The rows of the last frame, sorted by id (a repeated id is an error).
// Problems go to `errors`.
std::vector<FrameRow> read_last_frame_rows(const std::string& path, std::vector<InputError>& errors);

}  // namespace pneumap
