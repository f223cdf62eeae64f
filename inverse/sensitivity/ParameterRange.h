// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The ranges a sensitivity analysis explores: for each varied parameter its nominal value, its
// lower and upper bounds and whether it is sampled on a linear or a logarithmic scale, with a
// one-line reason for the range. Read from a CSV (configs/sensitivity-*.csv):
//   parameter,unit,nominal,lower,upper,scale,reason
// A design works on the unit cube; a range maps a coordinate u ∈ [0, 1] to a value.

#include <string>
#include <vector>

namespace jointcal
{
  struct ParameterRange
  {
    std::string name, unit;
    double nominal = 0, lower = 0, upper = 1;
    bool log_scale = false;
    std::string reason;

    double value(double u) const;       // lower + u (upper − lower), on the range's scale
    double coordinate(double x) const;  // the inverse: u of a value
  };

  // The ranges of a CSV file. Every parameter must be one of `known` (the scene's parameters).
  // Errors are one line naming the file, line and column (InputError).
  std::vector<ParameterRange> read_parameter_ranges(const std::string &file, const std::vector<std::string> &known);
  // The same from CSV text (the embedded defaults); `source` names it in messages.
  std::vector<ParameterRange> parse_parameter_ranges(const std::string &text, const std::string &source,
                                                     const std::vector<std::string> &known);
} // namespace jointcal
