// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The humerus part of `jointcal demo`: on the real 17-dpa coarse mesh (data/humerus) against the
// embedded measured group means, the growth fit at level (a), then the comparison of the paper's law
// with the law whose GSK101 group keeps a share α of the mechanosensitivity, which reads the fit's
// cycles and evaluations back from its journal; each with its result, summary and report.

#include <string>
#include <vector>

namespace jointcal
{
  // results (out): the result files written, for the demo's index.
  int run_humerus_demo(const std::string &directory, std::vector<std::string> &results);
} // namespace jointcal
