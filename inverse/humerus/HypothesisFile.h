// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// A list of growth hypotheses for `jointcal compare`, one per line, in three columns separated by
// blanks, then optional settings:
//   NAME  CONFIGURATION  FREE  [km-range=A,B]
// NAME: letters, digits, '-', '_'; CONFIGURATION: a .prm file set on top of the base configuration
// (a path relative to the list's folder), or '-' for the base alone; FREE: the free parameters,
// comma-separated, as `fit-growth --free` takes them (k_b,k_m first); km-range: the bounds of k_m
// in the unit of the hypothesis's stimulus (e.g. 1/s for stretch and tension; default: the
// command's --km-range). '#' starts a comment.

#include <string>
#include <vector>

namespace jointcal
{
  struct Hypothesis
  {
    std::string name;
    std::string configuration;     // the resolved path; empty for the base alone
    std::vector<std::string> free; // k_b, k_m, then alpha and load parameters
    std::vector<double> km_range;  // [lower, upper] or empty
  };

  // InputError "FILE:LINE: what is wrong" for a malformed line, a name given twice, a missing
  // configuration file, or an empty list.
  std::vector<Hypothesis> read_hypotheses(const std::string &file);
} // namespace jointcal
