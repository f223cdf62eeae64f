// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/statistics/GroupStatistics.h"

#include "forward/ParameterFile.h"

#include <cmath>
#include <stdexcept>

namespace jointcal
{
  std::vector<MetricStatistics> group_statistics(const MorphometricsTable &t)
  {
    const std::vector<std::string> groups = t.groups();
    std::vector<MetricStatistics> all;
    for (std::size_t k = 0; k < t.metrics.size(); ++k)
      {
        MetricStatistics s{t.metrics[k], groups, {}, {}, {}, {}};
        std::vector<std::vector<double>> values(groups.size());
        for (const auto &r : t.rows)
          values[std::size_t(std::find(groups.begin(), groups.end(), r.group) - groups.begin())].push_back(r.values[k]);
        for (const auto &v : values)
          {
            s.summaries.push_back(summarise(v));
            try
              {
                s.normality.push_back(shapiro_wilk(v));
              }
            catch (const std::invalid_argument &)
              {
                s.normality.push_back({NAN, NAN, 0, 0});
              }
          }
        if (groups.size() >= 2)
          {
            s.anova = one_way_anova(values);
            s.kruskal_wallis = kruskal_wallis(values);
          }
        all.push_back(s);
      }
    return all;
  }

  const MetricStatistics &statistics_of(const std::vector<MetricStatistics> &all, const std::string &metric)
  {
    for (const auto &s : all)
      if (s.metric == metric)
        return s;
    throw InputError("no metric column '" + metric + "' in the morphometrics table");
  }
} // namespace jointcal
