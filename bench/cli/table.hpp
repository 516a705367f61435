// A plain text table with aligned columns, for the terminal.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace gfo::cli {

class Table {
 public:
  explicit Table(std::vector<std::string> header) : rows_{std::move(header)} {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  // Columns are left-aligned and separated by two spaces; a rule follows the header.
  void print(std::ostream& out) const;

 private:
  std::vector<std::vector<std::string>> rows_;
};

// %.*g of value, "-" for NaN.
std::string format_number(double value, int significant_digits = 6);

}  // namespace gfo::cli
