#include "study/output/frames_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <iterator>
#include <string_view>
#include <type_traits>

namespace pneumap {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

template <class T>
bool parse_field(std::string_view text, T& out) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars refuses '+'
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  if constexpr (std::is_floating_point_v<T>) return std::isfinite(out);
  return true;
}

constexpr const char* frame_columns[] = {"t", "id", "x", "y", "vx", "vy", "omega"};
constexpr std::size_t max_row_errors = 20;  // a broken file should not flood the terminal

}  // namespace

FramesCsvReader::FramesCsvReader(std::string path) : path_(std::move(path)), in_(path_) {
  if (!in_) {
    errors_.push_back({path_, 0, "", "cannot open the frames file"});
    return;
  }
  std::string header;
  if (!std::getline(in_, header)) {
    errors_.push_back({path_, 0, "", "empty file (expected a header t,id,x,y,vx,vy,omega)"});
    return;
  }
  const std::vector<std::string_view> names = split_csv(header);
  fields_ = names.size();
  for (const char* column : frame_columns) {
    const auto it = std::find(names.begin(), names.end(), column);
    if (it == names.end()) {
      errors_.push_back(
          {path_, 1, "", fmt::format("the header has no column '{}' (expected t,id,x,y,vx,vy,omega)", column)});
      return;
    }
    columns_.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  ok_ = true;
}

void FramesCsvReader::bad_row(int line, std::string message) {
  if (++bad_rows_ <= max_row_errors) errors_.push_back({path_, line, "", std::move(message)});
}

bool FramesCsvReader::next(FrameRows& frame) {
  frame.rows.clear();
  if (!ok_) return false;
  bool started = false;
  if (pending_) {
    frame.t = pending_->first;
    frame.rows.push_back(pending_->second);
    pending_.reset();
    started = true;
  }
  std::string text;
  while (std::getline(in_, text)) {
    const int line = ++line_;
    if (trim(text).empty()) continue;
    const std::vector<std::string_view> fields = split_csv(text);
    if (fields.size() != fields_) {
      bad_row(line, fmt::format("expected {} fields, got {}", fields_, fields.size()));
      continue;
    }
    FrameRow row;
    row.line = line;
    double t = 0;
    double* targets[] = {&t, nullptr, &row.p.x, &row.p.y, &row.p.vx, &row.p.vy, &row.p.omega};
    std::string problem;
    for (std::size_t c = 0; c < std::size(frame_columns) && problem.empty(); ++c) {
      const std::string_view field = fields[columns_[c]];
      const bool ok = targets[c] ? parse_field(field, *targets[c]) : parse_field(field, row.id) && row.id >= 0;
      if (!ok)
        problem = fmt::format("{} '{}' is not a {}", frame_columns[c], field,
                              targets[c] ? "finite number" : "particle id (a whole number >= 0)");
    }
    if (!problem.empty()) {
      bad_row(line, std::move(problem));
      continue;
    }
    if (any_row_ && t < last_t_) {
      bad_row(line, fmt::format("t {:g} is earlier than the frame before it ({:g}): frames must be in time order", t,
                                last_t_));
      continue;
    }
    any_row_ = true;
    last_t_ = t;
    if (started && t != frame.t) {  // the first row of the next frame
      pending_.emplace(t, row);
      return true;
    }
    frame.t = t;
    frame.rows.push_back(row);
    started = true;
  }
  if (bad_rows_ > max_row_errors) {
    errors_.push_back({path_, 0, "", fmt::format("{} more bad rows not shown", bad_rows_ - max_row_errors)});
    bad_rows_ = max_row_errors;  // reported once
  }
  if (!any_row_ && bad_rows_ == 0 && !started) {
    errors_.push_back({path_, 0, "", "no particle rows after the header"});
    ok_ = false;
  }
  return started;
}

std::vector<FrameRow> read_last_frame_rows(const std::string& path, std::vector<InputError>& errors) {
  FramesCsvReader reader(path);
  FrameRows frame, last;
  while (reader.next(frame)) std::swap(frame, last);
  errors.insert(errors.end(), reader.errors().begin(), reader.errors().end());
  std::vector<FrameRow> rows = std::move(last.rows);
  std::sort(rows.begin(), rows.end(), [](const FrameRow& a, const FrameRow& b) { return a.id < b.id; });
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].id == rows[i - 1].id)
      errors.push_back({path, rows[i].line, "",
                        fmt::format("particle id {} appears twice in the last frame (also line {})", rows[i].id,
                                    rows[i - 1].line)});
  return rows;
}

}  // namespace pneumap
