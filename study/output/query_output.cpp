#include "study/output/query_output.hpp"

#include <cstdlib>

#include <fmt/format.h>

#include "study/output/json_writer.hpp"
#include "study/output/text_table.hpp"

namespace pneumap {
namespace {

std::string csv_field(const std::optional<std::string>& v) {
  if (!v) return "";
  if (v->find_first_of(",\"\n\r") == std::string::npos) return *v;
  std::string q = "\"";
  for (char c : *v) {
    if (c == '"') q += '"';
    q += c;
  }
  q += '"';
  return q;
}


// A number as a table shows it, rounded to what it means: seconds to
// 0.1 s (a column whose name says seconds), other decimals to 3
// significant figures (a loading of 0.0800477808 reads 0.08), whole
// numbers as they are. csv and json keep every digit.
std::string table_number(const std::string& column, const std::string& v) {
  if (v.find_first_of(".eE") == std::string::npos) return v;  // an INTEGER
  const double x = std::strtod(v.c_str(), nullptr);
  if (column.find("seconds") != std::string::npos) return fmt::format("{:.1f}", x);
  return fmt::format("{:.3g}", x);
}

}  // namespace

std::string format_query(const QueryResult& r, QueryFormat format) {
  std::string out;
  const std::size_t n = r.columns.size();
  if (format == QueryFormat::csv) {
    auto line = [&](auto&& cell) {
      for (std::size_t c = 0; c < n; ++c) {
        if (c) out += ',';
        out += csv_field(cell(c));
      }
      out += '\n';
    };
    line([&](std::size_t c) { return std::optional<std::string>(r.columns[c]); });
    for (const auto& row : r.rows) line([&](std::size_t c) { return row[c]; });
  } else if (format == QueryFormat::table) {
    std::vector<std::vector<std::string>> shown(1 + r.rows.size(), std::vector<std::string>(n));
    shown[0] = r.columns;
    for (std::size_t k = 0; k < r.rows.size(); ++k)
      for (std::size_t c = 0; c < n; ++c)
        if (const auto& v = r.rows[k][c]) shown[k + 1][c] = r.numeric[k][c] ? table_number(r.columns[c], *v) : *v;
    out = text_table(shown, true);
  } else {
    out += "[";
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
      out += k ? ",\n {" : "\n {";
      for (std::size_t c = 0; c < n; ++c) {
        const auto& v = r.rows[k][c];
        if (c) out += ", ";
        out += json_quote(r.columns[c]);
        out += ": ";
        out += !v ? std::string("null") : r.numeric[k][c] ? *v : json_quote(*v);
      }
      out += "}";
    }
    out += r.rows.empty() ? "]\n" : "\n]\n";
  }
  return out;
}

}  // namespace pneumap
