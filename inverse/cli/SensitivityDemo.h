// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The sensitivity part of `jointcal demo`: Sobol' indices of the closed-form indentation over its
// default ranges, with its result, summary and HTML report.

#include <string>
#include <vector>

namespace jointcal
{
  // results (out): the result files written, for the demo's index.
  int run_sensitivity_demo(const std::string &directory, std::vector<std::string> &results);
} // namespace jointcal
