// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/NloptStage.h"


namespace jointcal
{
  namespace
  {
    std::string termination(const nlopt::result r)
    {
      switch (r)
        {
          case nlopt::SUCCESS: return "success";
          case nlopt::STOPVAL_REACHED: return "objective below the stop value";
          case nlopt::FTOL_REACHED: return "objective tolerance reached";
          case nlopt::XTOL_REACHED: return "parameter tolerance reached";
          case nlopt::MAXEVAL_REACHED: return "evaluation limit reached";
          case nlopt::MAXTIME_REACHED: return "time limit reached";
          default: return "stopped (" + std::to_string(int(r)) + ")";
        }
    }
  } // namespace

  std::string run_nlopt_stage(nlopt::opt &opt, std::vector<double> &x, const nlopt::func f, void *data,
                              const std::vector<double> &xtol)
  {
    opt.set_min_objective(f, data);
    opt.set_xtol_abs(xtol);
    double value = 0;
    try
      {
        return termination(opt.optimize(x, value));
      }
    catch (const nlopt::roundoff_limited &)
      {
        return "round-off limited";
      }
  }

  std::vector<double> even_grid(const double a, const double b, const unsigned int n)
  {
    std::vector<double> x;
    for (unsigned int i = 0; i < n; ++i)
      x.push_back(n == 1 ? 0.5 * (a + b) : a + (b - a) * i / (n - 1));
    return x;
  }
} // namespace jointcal
