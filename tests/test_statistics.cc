// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Group statistics of the measured morphometrics: the paper's Figure 3a p-values (one-way ANOVA,
// each limb a sample), the per-animal analysis, Shapiro–Wilk and Kruskal–Wallis against an
// independent implementation (scipy.stats 1.10.1: shapiro, kruskal, f_oneway on the same data), and
// the reader's messages.
#include "forward/ParameterFile.h"
#include "inverse/statistics/GroupStatistics.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace jointcal;

namespace
{
  const std::string measured = JOINTCAL_DATA "/morphometrics/humeri_morphometrics.csv";

  std::string message_of(const std::string &text)
  {
    const std::string file = testing::TempDir() + "jointcal-morphometrics.csv";
    std::ofstream(file) << text;
    try
      {
        read_morphometrics_csv(file);
      }
    catch (const InputError &e)
      {
        const std::string m = e.what();
        return m.substr(m.find(".csv") + 4);
      }
    return "no error";
  }
} // namespace

TEST(Statistics, PerLimbAnovaReproducesFigure3a)
{
  const auto st = group_statistics(read_morphometrics_csv(measured));
  // Figure 3a: lateral area 4.4e-4, lateral volume 3.9e-4, medial volume 4.6e-3, medial area 0.054,
  // diameter 0.95 (two significant figures).
  EXPECT_NEAR(statistics_of(st, "lateral_epicondyle_area").anova.p, 4.4e-4, 0.05e-4);
  EXPECT_NEAR(statistics_of(st, "lateral_epicondyle_volume").anova.p, 3.9e-4, 0.05e-4);
  EXPECT_NEAR(statistics_of(st, "medial_epicondyle_volume").anova.p, 4.6e-3, 0.05e-3);
  EXPECT_NEAR(statistics_of(st, "medial_epicondyle_area").anova.p, 0.054, 0.0005);
  EXPECT_NEAR(statistics_of(st, "fitted_diameter_um").anova.p, 0.95, 0.005);
  const auto &lateral = statistics_of(st, "lateral_epicondyle_area");
  EXPECT_EQ(lateral.groups, (std::vector<std::string>{"control", "gsk101"}));
  EXPECT_EQ(lateral.summaries[0].n, 10u);
  EXPECT_EQ(lateral.summaries[1].n, 12u);
  EXPECT_NEAR(lateral.anova.statistic, 17.6843, 1e-4);
  EXPECT_EQ(lateral.anova.df2, 20.0);
  // scipy.stats.kruskal: H = 13.1522, p = 2.87186e-4 (no ties here).
  EXPECT_NEAR(lateral.kruskal_wallis.statistic, 13.1522, 1e-4);
  EXPECT_NEAR(lateral.kruskal_wallis.p, 2.87186e-4, 1e-9);
}

TEST(Statistics, PerAnimalMedialVolumeIsNoLongerSignificant)
{
  const MorphometricsTable animals = read_morphometrics_csv(measured).per_animal();
  EXPECT_EQ(animals.rows.size(), 12u);
  const auto st = group_statistics(animals);
  // scipy.stats.f_oneway on the animal means: F = 4.57448, p = 0.0581522.
  EXPECT_NEAR(statistics_of(st, "medial_epicondyle_volume").anova.p, 0.0581522, 1e-6);
  EXPECT_GT(statistics_of(st, "medial_epicondyle_volume").anova.p, 0.05);
  EXPECT_NEAR(statistics_of(st, "lateral_epicondyle_area").anova.p, 0.00886876, 1e-7);
  // Kruskal–Wallis with ties in the ranks of the animal means (scipy: H = 0.102564, p = 0.748774).
  EXPECT_NEAR(statistics_of(st, "fitted_diameter_um").kruskal_wallis.p, 0.748774, 1e-6);
}

TEST(Statistics, ShapiroWilkMatchesRoystonsAlgorithm)
{
  const auto limb = group_statistics(read_morphometrics_csv(measured));
  const auto animal = group_statistics(read_morphometrics_csv(measured).per_animal());
  // scipy.stats.shapiro (Royston's algorithm AS R94) on the same groups: n = 10, 12 and 6.
  const auto &a = statistics_of(limb, "lateral_epicondyle_area");
  EXPECT_NEAR(a.normality[0].statistic, 0.823462, 1e-6);
  EXPECT_NEAR(a.normality[0].p, 0.027905, 1e-5);
  EXPECT_NEAR(a.normality[1].statistic, 0.914733, 1e-6);
  EXPECT_NEAR(a.normality[1].p, 0.245222, 1e-5);
  const auto &d = statistics_of(animal, "fitted_diameter_um");
  EXPECT_NEAR(d.normality[1].statistic, 0.719241, 1e-6);
  EXPECT_NEAR(d.normality[1].p, 0.009797, 1e-5);
  EXPECT_NEAR(shapiro_wilk({1.0, 2.0, 4.0}).p, 0.636886, 1e-5); // n = 3: exact formula (scipy 0.636886)
  EXPECT_THROW(shapiro_wilk({1.0, 1.0, 1.0}), std::invalid_argument);
}

TEST(Statistics, MalformedTablesAreNamed)
{
  EXPECT_EQ(message_of(""), ": empty file (no header row)");
  EXPECT_EQ(message_of("group,side,area\nc,left,1\n"), ":1: missing column 'animal'");
  EXPECT_EQ(message_of("group,animal,side,area\nc,1,left,1\nc,2,left,x\n"), ":3: column 'area': 'x' is not a number");
  EXPECT_EQ(message_of("group,animal,side,area\nc,1,left,1\nc,2,left,nan\n"), ":3: column 'area': 'nan' is not finite");
  EXPECT_EQ(message_of("group,animal,side,area\nc,1,left\n"), ":2: 3 cells, the header has 4");
  EXPECT_EQ(message_of("group,animal,side,area\n"), ":1: no data rows after the header");
}
