// Plain text tables with aligned columns, for the terminal: one formatter for every command.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include <gfo/common/format.hpp>  // format_significant, for the cells

namespace gfo {

// Left-aligned columns separated by two spaces, a rule of dashes under the first row (the
// header). Rows may have fewer cells than the widest.
std::string align_columns(const std::vector<std::vector<std::string>>& rows);

// The same rows as a Markdown table, the first row its header; columns first_number to
// last_number (0-based, inclusive) are right-aligned, as numbers read best.
std::string markdown_table(const std::vector<std::vector<std::string>>& rows,
                           std::size_t first_number, std::size_t last_number);

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : rows_{std::move(header)} {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  std::string str() const { return align_columns(rows_); }
  void print(std::ostream& out) const { out << str(); }

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace gfo
