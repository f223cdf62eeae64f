// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/StatsCommand.h"

#include "forward/ParameterFile.h"
#include "inverse/RunOutputs.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/statistics/GroupStatistics.h"
#include "forward/io/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

namespace jointcal
{
  namespace
  {
    // The sampling units reported.
    enum class ReportedUnits
    {
      limb,
      animal,
      both
    };
    const Words<ReportedUnits> &reported_units()
    {
      static const Words<ReportedUnits> words{{"limb", ReportedUnits::limb}, {"animal", ReportedUnits::animal},
                                              {"both", ReportedUnits::both}};
      return words;
    }

    struct StatsSettings
    {
      std::string csv, summary;
      ReportedUnits units = ReportedUnits::both;
    };

    void print_statistics(const std::string &title, const std::vector<MetricStatistics> &all)
    {
      std::printf("\n%s\n", title.c_str());
      const auto &groups = all.front().groups;
      std::printf("%-28s", "");
      for (const auto &g : groups)
        std::printf(" | %-46s", g.c_str());
      std::printf("\n%-28s", "metric");
      for (std::size_t g = 0; g < groups.size(); ++g)
        std::printf(" | %3s %11s %10s %10s %7s", "n", "mean", "SD", "SE", "SW p");
      std::printf(" | %8s %9s | %8s %9s\n", "ANOVA F", "p", "KW H", "p");
      for (const auto &s : all)
        {
          std::printf("%-28s", s.metric.c_str());
          for (std::size_t g = 0; g < groups.size(); ++g)
            std::printf(" | %3u %11.4g %10.3g %10.3g %7.3f", s.summaries[g].n, s.summaries[g].mean,
                        s.summaries[g].sd, s.summaries[g].se, s.normality[g].p);
          std::printf(" | %8.3f %9.2e | %8.3f %9.2e\n", s.anova.statistic, s.anova.p, s.kruskal_wallis.statistic,
                      s.kruskal_wallis.p);
        }
    }

    nlohmann::json to_json(const std::vector<MetricStatistics> &all)
    {
      nlohmann::json metrics;
      for (const auto &s : all)
        {
          nlohmann::json m;
          for (std::size_t g = 0; g < s.groups.size(); ++g)
            m["groups"][s.groups[g]] = {{"n", s.summaries[g].n}, {"mean", s.summaries[g].mean},
                                        {"sd", s.summaries[g].sd}, {"se", s.summaries[g].se},
                                        {"shapiro_wilk_W", finite_or_null(s.normality[g].statistic)},
                                        {"shapiro_wilk_p", finite_or_null(s.normality[g].p)}};
          m["anova"] = {{"F", s.anova.statistic}, {"df", {s.anova.df1, s.anova.df2}}, {"p", s.anova.p}};
          m["kruskal_wallis"] = {{"H", s.kruskal_wallis.statistic}, {"df", s.kruskal_wallis.df1},
                                 {"p", s.kruskal_wallis.p}};
          metrics[s.metric] = m;
        }
      return metrics;
    }

    int run_stats(const StatsSettings &s)
    {
      require_writable("--summary", s.summary);
      const MorphometricsTable limbs = read_morphometrics_csv(s.csv);
      if (limbs.groups().size() < 2)
        throw InputError(s.csv + ": one group only ('" + limbs.groups().front() + "'); the tests compare groups");
      std::printf("%s: %zu limbs, groups:", s.csv.c_str(), limbs.rows.size());
      for (const auto &g : limbs.groups())
        std::printf(" %s", g.c_str());
      std::printf("\nSW p: Shapiro-Wilk normality per group; ANOVA: one-way; KW: Kruskal-Wallis (ties corrected)\n");
      nlohmann::json j;
      j["command"] = "stats";
      j["input"] = s.csv;
      j["units"] = "as the input columns (areas in R^2, volumes in R^3, diameters in um)";
      if (s.units != ReportedUnits::animal)
        {
          const auto st = group_statistics(limbs);
          print_statistics("per limb (each limb an independent sample)", st);
          j["per_limb"] = to_json(st);
        }
      if (s.units != ReportedUnits::limb)
        {
          const MorphometricsTable animals = limbs.per_animal();
          const auto st = group_statistics(animals);
          print_statistics("per animal (left and right limbs averaged; " + std::to_string(animals.rows.size()) +
                             " animals)", st);
          j["per_animal"] = to_json(st);
        }
      if (!s.summary.empty())
        {
          j["status"] = "done";
          std::vector<std::string> outputs; // the summary is the only file
          write_json_summary(s.summary, j, outputs);
          print_outputs(outputs);
        }
      return 0;
    }
  } // namespace

  void add_stats_command(CLI::App &app, int &status)
  {
    auto s = std::make_shared<StatsSettings>();
    auto *cmd = app.add_subcommand("stats", "group statistics of measured morphometrics: mean, SD, SE, Shapiro-Wilk, "
                                            "one-way ANOVA, Kruskal-Wallis, per limb and per animal");
    cmd->add_option("CSV", s->csv, "per-limb table: group, animal, side, metric columns "
                                   "(data/morphometrics/humeri_morphometrics.csv)")
      ->required()->check(CLI::ExistingFile);
    add_choice(*cmd, "--unit", s->units, reported_units(), "limb | animal | both (default both)");
    cmd->add_option("--summary", s->summary, "JSON summary file");
    cmd->callback([s, &status]() { status = run_stats(*s); });
  }
} // namespace jointcal
