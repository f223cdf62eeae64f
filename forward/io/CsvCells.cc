// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/io/CsvCells.h"

#include "forward/ParameterFile.h" // parse_number, InputError

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace jointcal
{
  std::string csv_trim(const std::string &s)
  {
    const auto b = s.find_first_not_of(" \t\r\"");
    const auto e = s.find_last_not_of(" \t\r\"");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }

  std::string lower_case(std::string s)
  {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
  }

  std::vector<std::string> split_cells(const std::string &line, const char delimiter)
  {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, delimiter))
      cells.push_back(csv_trim(cell));
    if (!line.empty() && line.back() == delimiter)
      cells.emplace_back();
    return cells;
  }

  std::vector<std::string> split_csv_line(const std::string &line) { return split_cells(line, ','); }

  std::string csv_where(const std::string &file, std::size_t line) { return file + ":" + std::to_string(line) + ": "; }

  std::vector<std::string> open_csv(std::ifstream &in, const std::string &file, std::string &text, std::size_t &line_no)
  {
    in.open(file);
    if (!in)
      throw InputError(file + ": cannot open the file");
    line_no = 0;
    if (!next_csv_line(in, text, line_no))
      throw InputError(file + ": empty file (no header row)");
    return split_csv_line(text);
  }

  bool next_csv_line(std::istream &in, std::string &text, std::size_t &line_no)
  {
    while (std::getline(in, text))
      {
        ++line_no;
        const std::string t = csv_trim(text);
        if (!t.empty() && t[0] != '#')
          return true;
      }
    return false;
  }

  std::vector<std::string> csv_row(const std::string &text, const std::size_t header_cells, const std::string &at)
  {
    std::vector<std::string> cells = split_csv_line(text);
    if (cells.size() != header_cells)
      throw InputError(at + std::to_string(cells.size()) + " cells, the header has " + std::to_string(header_cells));
    return cells;
  }

  double csv_number(const std::string &cell, const std::string &column, const std::string &at)
  {
    double v = 0;
    if (!parse_number(cell, v))
      throw InputError(at + "column '" + column + "': '" + cell + "' is not a number");
    if (!std::isfinite(v))
      throw InputError(at + "column '" + column + "': '" + cell + "' is not finite");
    return v;
  }
} // namespace jointcal
