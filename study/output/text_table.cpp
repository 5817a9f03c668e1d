#include "study/output/text_table.hpp"

#include <algorithm>

namespace pneumap {

std::string text_table(const std::vector<std::vector<std::string>>& rows, bool rule) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c)
      out += cells[c] + std::string(width[c] - cells[c].size() + (c + 1 < cells.size() ? 2 : 0), ' ');
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += "\n";
  };
  for (std::size_t k = 0; k < rows.size(); ++k) {
    line(rows[k]);
    if (k == 0 && rule) {
      std::vector<std::string> dashes;
      for (std::size_t c = 0; c < rows[0].size(); ++c) dashes.push_back(std::string(width[c], '-'));
      line(dashes);
    }
  }
  return out;
}

}  // namespace pneumap
