// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Classical tests of group differences and of normality, for the measured morphometrics:
// Shapiro–Wilk (Royston's 1995 approximation, n = 3 … 5000), one-way ANOVA and Kruskal–Wallis
// (with the correction for ties).

#include <vector>

namespace jointcal
{
  struct Summary
  {
    unsigned int n = 0;
    double mean = 0, sd = 0, se = 0; // sd with n − 1; se = sd/√n
  };
  Summary summarise(const std::vector<double> &x);

  struct TestResult
  {
    double statistic = 0, p = 1;     // W, F or H, and its p-value
    double df1 = 0, df2 = 0;         // degrees of freedom (df2: ANOVA only)
  };

  TestResult shapiro_wilk(std::vector<double> x);                       // throws for n < 3 or constant x
  TestResult one_way_anova(const std::vector<std::vector<double>> &groups);
  TestResult kruskal_wallis(const std::vector<std::vector<double>> &groups);
} // namespace jointcal
