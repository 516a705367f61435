#include <gfo/common/text_table.hpp>

#include <algorithm>

namespace gfo {

std::string align_columns(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t i = 0; i < row.size(); ++i)
      widths[i] = std::max(widths[i], row[i].size());
  }
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::string line;
    for (std::size_t i = 0; i < rows[r].size(); ++i) {
      line += rows[r][i];
      if (i + 1 < rows[r].size()) line += std::string(widths[i] - rows[r][i].size() + 2, ' ');
    }
    out += line + '\n';
    if (r == 0) {
      std::size_t total = 0;
      for (const std::size_t w : widths)
        total += w + 2;
      out += std::string(total > 2 ? total - 2 : 0, '-') + '\n';
    }
  }
  return out;
}

std::string markdown_table(const std::vector<std::vector<std::string>>& rows,
                           std::size_t first_number, std::size_t last_number) {
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out += "|";
    for (const auto& cell : rows[r])
      out += " " + cell + " |";
    out += "\n";
    if (r == 0) {
      out += "|";
      for (std::size_t i = 0; i < rows[r].size(); ++i)
        out += i >= first_number && i <= last_number ? " ---: |" : " --- |";
      out += "\n";
    }
  }
  return out;
}

}  // namespace gfo
