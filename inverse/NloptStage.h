// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// What the fits' NLopt searches share: one stage run to its end, where round-off ends the stage
// instead of the fit, and the reason it ended said in words; an even grid over a range. The
// objectives catch their models' failures themselves: NLopt would replace any exception that
// escapes one by a bare "nlopt failure".

#include <nlopt.hpp>

#include <string>
#include <vector>

namespace jointcal
{
  // Minimises f from x (updated) with absolute step tolerances xtol; returns why the stage ended.
  std::string run_nlopt_stage(nlopt::opt &opt, std::vector<double> &x, nlopt::func f, void *data,
                              const std::vector<double> &xtol);

  // n points from a to b (n = 1: the midpoint).
  std::vector<double> even_grid(double a, double b, unsigned int n);
} // namespace jointcal
