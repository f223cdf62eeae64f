// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/GrowthTargets.h"

#include "forward/ParameterFile.h"
#include "forward/io/CsvCells.h"
#include "inverse/statistics/GroupStatistics.h"
#include "inverse/statistics/MorphometricsTable.h"

#include "EmbeddedGrowthTargets.h" // generated from configs/growth-targets.csv

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace jointcal
{
  namespace
  {
    std::size_t column(const std::vector<std::string> &header, const std::string &name, const std::string &at)
    {
      const auto it = std::find(header.begin(), header.end(), name);
      if (it == header.end())
        throw InputError(at + "the summary has no column '" + name + "'");
      return std::size_t(it - header.begin());
    }

    // Rows group, metric, unit, n, mean, sd, se.
    GrowthTargets read_summary(std::istream &in, const std::string &name, const SampleUnit sample_unit)
    {
      const std::string unit = word(sample_units(), sample_unit); // as the table's column 'unit' writes it
      std::string text;
      std::size_t line = 0;
      next_csv_line(in, text, line);
      const std::vector<std::string> header = split_csv_line(text);
      const std::string head = csv_where(name, line);
      const std::size_t g = column(header, "group", head), m = column(header, "metric", head),
                        u = column(header, "unit", head), n = column(header, "n", head),
                        mean = column(header, "mean", head), se = column(header, "se", head);
      GrowthTargets t;
      t.source = name, t.unit = sample_unit;
      std::map<std::string, bool> seen;
      while (next_csv_line(in, text, line))
        {
          const std::string at = csv_where(name, line);
          const std::vector<std::string> cells = csv_row(text, header.size(), at);
          if (cells[u] != unit)
            continue;
          const std::string group = lower_case(cells[g]);
          const auto k = std::find(fitted_metrics.begin(), fitted_metrics.end(), cells[m]);
          if (k == fitted_metrics.end() || (group != "control" && group != "gsk101"))
            continue;
          const double count = csv_number(cells[n], "n", at);
          if (!(count >= 2 && count <= 1e9 && count == std::floor(count)))
            throw InputError(at + "column 'n': '" + cells[n] + "' is not a sample count (a whole number, at least 2)");
          MetricTarget target{unsigned(count), csv_number(cells[mean], "mean", at), csv_number(cells[se], "se", at)};
          if (!(target.se > 0))
            throw InputError(at + "column 'se': the standard error must be positive");
          (group == "control" ? t.control : t.gsk101)[std::size_t(k - fitted_metrics.begin())] = target;
          seen[group + "/" + cells[m]] = true;
        }
      for (const char *group : {"control", "gsk101"})
        for (const auto &metric : fitted_metrics)
          if (!seen.count(std::string(group) + "/" + metric))
            throw InputError(name + ": no row for group '" + group + "', metric '" + metric + "', unit '" + unit + "'");
      return t;
    }

    // The sample covariance of the group's fitted metrics over its rows, divided by their number
    // (the covariance of the means); InputError when a value is missing.
    MetricCovariance covariance_of_means(const MorphometricsTable &table, const std::string &group,
                                         const std::string &file)
    {
      std::array<std::size_t, n_fitted_metrics> column{};
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        column[k] = std::size_t(std::find(table.metrics.begin(), table.metrics.end(), fitted_metrics[k]) -
                                table.metrics.begin());
      std::vector<MetricValues> x;
      for (const auto &row : table.rows)
        if (lower_case(row.group) == group)
          {
            MetricValues v{};
            for (std::size_t k = 0; k < n_fitted_metrics; ++k)
              if (!std::isfinite(v[k] = row.values[column[k]]))
                throw InputError(file + ": group '" + group + "', animal " + row.animal + " " + row.side + ": no value of " +
                                 fitted_metrics[k] + " (the covariance of the metrics needs every limb's four)");
            x.push_back(v);
          }
      MetricValues mean{};
      for (const auto &v : x)
        for (std::size_t k = 0; k < n_fitted_metrics; ++k)
          mean[k] += v[k] / double(x.size());
      MetricCovariance c{};
      const double n = double(x.size());
      for (const auto &v : x)
        for (std::size_t i = 0; i < n_fitted_metrics; ++i)
          for (std::size_t j = 0; j < n_fitted_metrics; ++j)
            c[i][j] += (v[i] - mean[i]) * (v[j] - mean[j]) / ((n - 1) * n);
      return c;
    }

    // A per-limb table: the group statistics of each metric.
    GrowthTargets read_table(const std::string &file, const SampleUnit sample_unit)
    {
      const std::string unit = word(sample_units(), sample_unit);
      MorphometricsTable table = read_morphometrics_csv(file);
      if (sample_unit == SampleUnit::animal)
        table = table.per_animal();
      // The group tests below need two samples of each group (else they throw, not naming the file).
      for (const char *group : {"control", "gsk101"})
        {
          const auto n = std::count_if(table.rows.begin(), table.rows.end(),
                                       [&](const MorphometricsTable::Row &r) { return lower_case(r.group) == group; });
          if (n < 2)
            throw InputError(file + ": group '" + group + "' has " + std::to_string(n) + " " + unit +
                             "(s); a standard error needs 2");
        }
      const auto stats = group_statistics(table);
      GrowthTargets t;
      t.source = file, t.unit = sample_unit;
      for (std::size_t k = 0; k < n_fitted_metrics; ++k)
        {
          if (std::find(table.metrics.begin(), table.metrics.end(), fitted_metrics[k]) == table.metrics.end())
            throw InputError(file + ": no column '" + fitted_metrics[k] + "'");
          const MetricStatistics &s = statistics_of(stats, fitted_metrics[k]);
          for (const char *group : {"control", "gsk101"})
            {
              std::size_t index = s.groups.size();
              for (std::size_t i = 0; i < s.groups.size(); ++i)
                if (lower_case(s.groups[i]) == group)
                  index = i;
              if (index == s.groups.size())
                throw InputError(file + ": no group '" + group + "' (the fit needs control and gsk101)");
              const Summary &x = s.summaries[index];
              if (x.n < 2)
                throw InputError(file + ": group '" + group + "' has " + std::to_string(x.n) +
                                 " sample(s) of " + fitted_metrics[k] + "; a standard error needs 2");
              (std::string(group) == "control" ? t.control : t.gsk101)[k] = {x.n, x.mean, x.se};
            }
        }
      t.control_covariance = covariance_of_means(table, "control", file);
      t.gsk101_covariance = covariance_of_means(table, "gsk101", file);
      t.has_covariance = true;
      return t;
    }
  } // namespace

  GrowthTargets read_growth_targets(const std::string &file, const SampleUnit unit)
  {
    std::ifstream in;
    std::string text;
    std::size_t line = 0;
    const std::vector<std::string> header = open_csv(in, file, text, line);
    const bool summary = std::find(header.begin(), header.end(), "metric") != header.end();
    if (!summary)
      return read_table(file, unit);
    in.clear();
    in.seekg(0);
    return read_summary(in, file, unit);
  }

  GrowthTargets embedded_growth_targets(const SampleUnit unit)
  {
    std::istringstream in(embedded_growth_targets_csv);
    return read_summary(in, "configs/growth-targets.csv (embedded)", unit);
  }
} // namespace jointcal
