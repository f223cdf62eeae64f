// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/ParameterRange.h"

#include "forward/ParameterFile.h"
#include "forward/io/CsvCells.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace jointcal
{
  double ParameterRange::value(const double u) const
  {
    return log_scale ? lower * std::pow(upper / lower, u) : lower + u * (upper - lower);
  }

  double ParameterRange::coordinate(const double x) const
  {
    return log_scale ? std::log(x / lower) / std::log(upper / lower) : (x - lower) / (upper - lower);
  }

  namespace
  {
    const std::vector<std::string> columns = {"parameter", "unit", "nominal", "lower", "upper", "scale", "reason"};

    std::vector<ParameterRange> parse(std::istream &in, const std::string &source, const std::vector<std::string> &known)
    {
      std::string text;
      std::size_t line = 0;
      if (!next_csv_line(in, text, line))
        throw InputError(source + ": empty file (no header row)");
      if (split_csv_line(text) != columns)
        throw InputError(csv_where(source, line) + "the header must be parameter,unit,nominal,lower,upper,scale,reason");
      std::vector<ParameterRange> ranges;
      while (next_csv_line(in, text, line))
        {
          const std::string at = csv_where(source, line);
          std::vector<std::string> cells = split_csv_line(text);
          if (cells.size() < columns.size())
            throw InputError(at + std::to_string(cells.size()) + " cells, the header has 7");
          ParameterRange r;
          r.name = cells[0], r.unit = cells[1];
          if (std::find(known.begin(), known.end(), r.name) == known.end())
            {
              std::string list;
              for (const auto &k : known)
                list += (list.empty() ? "" : ", ") + k;
              throw InputError(at + "column 'parameter': '" + r.name + "' is not a parameter of this scene (" + list + ")");
            }
          for (const auto &other : ranges)
            if (other.name == r.name)
              throw InputError(at + "column 'parameter': '" + r.name + "' is given twice");
          r.nominal = csv_number(cells[2], "nominal", at);
          r.lower = csv_number(cells[3], "lower", at);
          r.upper = csv_number(cells[4], "upper", at);
          if (cells[5] != "linear" && cells[5] != "log")
            throw InputError(at + "column 'scale': '" + cells[5] + "' must be linear or log");
          r.log_scale = cells[5] == "log";
          for (std::size_t k = 6; k < cells.size(); ++k) // the reason may hold commas
            r.reason += (k > 6 ? "," : "") + cells[k];
          if (!(r.upper > r.lower))
            throw InputError(at + "column 'upper': " + r.name + " needs lower < upper");
          if (r.log_scale && !(r.lower > 0))
            throw InputError(at + "column 'lower': " + r.name + " on a log scale needs lower > 0");
          if (!std::isfinite(r.log_scale ? r.upper / r.lower : r.upper - r.lower))
            throw InputError(at + "column 'upper': the range of " + r.name + " is too wide for a double (" +
                             (r.log_scale ? "upper / lower" : "upper - lower") + " overflows)");
          if (!(r.nominal >= r.lower && r.nominal <= r.upper))
            throw InputError(at + "column 'nominal': " + r.name + " = " + cells[2] + " lies outside [lower, upper]");
          if (r.reason.empty())
            throw InputError(at + "column 'reason': say why the range of " + r.name + " is what it is");
          ranges.push_back(r);
        }
      if (ranges.empty())
        throw InputError(source + ": no parameter ranges (one row per varied parameter)");
      return ranges;
    }
  } // namespace

  std::vector<ParameterRange> read_parameter_ranges(const std::string &file, const std::vector<std::string> &known)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file + ": cannot open the file");
    return parse(in, file, known);
  }

  std::vector<ParameterRange> parse_parameter_ranges(const std::string &text, const std::string &source,
                                                     const std::vector<std::string> &known)
  {
    std::istringstream in(text);
    return parse(in, source, known);
  }
} // namespace jointcal
