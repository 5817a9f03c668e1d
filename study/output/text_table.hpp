#pragma once
// Rows of cells as a plain-text table: columns aligned, two spaces apart,
// no trailing blanks. What `query --format table` and `check STUDY` print.

#include <string>
#include <vector>

namespace pneumap {

// rows[0] is the header; with `rule` a line of dashes follows it.
std::string text_table(const std::vector<std::vector<std::string>>& rows, bool rule);

}  // namespace pneumap
