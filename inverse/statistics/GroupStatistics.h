// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Per metric of a morphometrics table: each group's mean, SD, SE and Shapiro–Wilk normality, and
// the tests of a group difference (one-way ANOVA, Kruskal–Wallis).

#include "inverse/statistics/GroupTests.h"
#include "inverse/statistics/MorphometricsTable.h"

#include <string>
#include <vector>

namespace jointcal
{
  struct MetricStatistics
  {
    std::string metric;
    std::vector<std::string> groups;
    std::vector<Summary> summaries;     // per group
    std::vector<TestResult> normality;  // per group; NaN where undefined (n < 3 or constant values)
    TestResult anova, kruskal_wallis;
  };

  std::vector<MetricStatistics> group_statistics(const MorphometricsTable &table);
  const MetricStatistics &statistics_of(const std::vector<MetricStatistics> &all, const std::string &metric);
} // namespace jointcal
