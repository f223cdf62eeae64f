// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The comparison of growth hypotheses: its scores are the textbook formulas (values computed by
// hand and with scipy.stats), its nested tests find the pairs and use the boundary mixture where
// the null sits on a bound, the bootstrap's replicates are drawn with the targets' covariance, and a
// list of hypotheses is read or refused naming the file and line.
#include "forward/io/InputError.h"
#include "inverse/humerus/HypothesisComparison.h"
#include "inverse/humerus/HypothesisFile.h"
#include "inverse/humerus/NestedBootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace jointcal;

namespace
{
  HypothesisScore score(const std::string &name, double chi2, std::vector<std::string> free,
                        const std::string &configuration = "base", unsigned int observations = 8)
  {
    HypothesisScore s;
    s.name = name, s.chi2 = chi2, s.free = std::move(free), s.configuration = configuration;
    s.observations = observations, s.on_bound = {"alpha"};
    return s;
  }

  std::string write_list(const std::string &name, const std::string &text)
  {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
  }

  std::string error_of(const std::string &file)
  {
    try
      {
        read_hypotheses(file);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(HypothesisComparison, ScoresAreTheTextbookFormulas)
{
  const HypothesisScore s = score("paper", 10, {"k_b", "k_m"});
  EXPECT_DOUBLE_EQ(s.aic(), 14);                          // χ² + 2k
  EXPECT_NEAR(s.aicc(), 14 + 2.0 * 2 * 3 / 5, 1e-12);     // + 2k(k + 1)/(n − k − 1)
  EXPECT_NEAR(s.bic(), 14.158883083359672, 1e-12);        // χ² + k ln 8
  EXPECT_NEAR(s.p_value(), 0.12465201948308108, 1e-10);   // scipy.stats.chi2.sf(10, 6)
  EXPECT_EQ(s.degrees_of_freedom(), 6);
  // Six free parameters leave n − k − 1 = 1: AICc still defined; seven: not.
  EXPECT_TRUE(std::isnan(score("many", 1, {"a", "b", "c", "d", "e", "f", "g"}).aicc()));
}

TEST(HypothesisComparison, AkaikeWeightsAndTheBoundaryMixture)
{
  // paper: AICc 20 + 4 + 2.4 = 26.4; alpha: 16 + 6 + 2·3·4/4 = 28: Δ = 1.6.
  const HypothesisRanking r = rank_hypotheses({score("paper", 20, {"k_b", "k_m"}),
                                               score("alpha", 16, {"k_b", "k_m", "alpha"}),
                                               score("other", 15, {"k_b", "k_m", "alpha"}, "seepage")});
  EXPECT_EQ(r.criterion, "AICc");
  ASSERT_EQ(r.order.size(), 3u);
  EXPECT_EQ(r.scores[r.order[0]].name, "paper");
  EXPECT_NEAR(r.delta[1], 1.6, 1e-12);
  const double sum = 1 + std::exp(-0.8) + std::exp(-0.5 * (27 - 26.4));
  EXPECT_NEAR(r.weight[0], 1 / sum, 1e-12);
  EXPECT_NEAR(r.weight[0] + r.weight[1] + r.weight[2], 1, 1e-12);
  // One nested pair: "other" has another configuration.
  ASSERT_EQ(r.nested.size(), 1u);
  const NestedTest &t = r.nested[0];
  EXPECT_EQ(t.null, "paper");
  EXPECT_EQ(t.alternative, "alpha");
  EXPECT_TRUE(t.boundary);
  EXPECT_NEAR(t.delta_chi2, 4, 1e-12);
  EXPECT_NEAR(t.likelihood_ratio_p, 0.022750131948179285, 1e-10); // ½ scipy.stats.chi2.sf(4, 1)
  EXPECT_NEAR(t.dispersion, 3.2, 1e-12);                          // 16/5
  EXPECT_NEAR(t.scaled_f_p, 0.31437263764701695, 1e-9);           // scipy.stats.f.sf(4/3.2, 1, 5)
  EXPECT_EQ(t.reading.rfind("read the scaled F: chi2/nu = 3.2 of 'alpha'", 0), 0u) << t.reading;
}

TEST(HypothesisComparison, AnInteriorParameterIsTestedByTheChiSquareOfItsCount)
{
  HypothesisScore wide = score("wide", 6, {"k_b", "k_m", "radius_azimuth"});
  const HypothesisRanking r = rank_hypotheses({score("paper", 10, {"k_b", "k_m"}), wide});
  ASSERT_EQ(r.nested.size(), 1u);
  EXPECT_FALSE(r.nested[0].boundary);
  EXPECT_NEAR(r.nested[0].likelihood_ratio_p, 0.04550026389635857, 1e-10); // scipy.stats.chi2.sf(4, 1)
  EXPECT_EQ(r.nested[0].reading, "read the likelihood ratio");
}

TEST(HypothesisComparison, NestingIsTheSameConfigurationAndFewerOfTheSameParameters)
{
  EXPECT_TRUE(nests("base", {"k_b", "k_m"}, "base", {"k_b", "k_m", "alpha"}));
  EXPECT_FALSE(nests("base", {"k_b", "k_m"}, "gamma-2.prm", {"k_b", "k_m", "alpha"})); // another model
  EXPECT_FALSE(nests("base", {"k_b", "k_m"}, "base", {"k_m", "k_b"}));                  // the same parameters
  EXPECT_FALSE(nests("base", {"k_b", "k_m", "alpha"}, "base", {"k_b", "k_m", "ulna_intensity_ratio"}));
}

TEST(NestedBootstrap, ReplicatesAreDrawnAboutThePredictionWithTheTargetsCovariance)
{
  // A group's means with SEs (0.1, 0.2, 0.05, 0.3) and correlation 0.8 between the first two (and
  // 0.5 between the last two): over 20000 replicates the mean of each drawn metric lies within 4
  // standard errors of the mean (SE/√20000) of the prediction, and the sample covariance within 4 %
  // of C (the relative standard error of a sample variance is √(2/N) = 1 %). Without --correlated
  // the draws are independent.
  GrowthTargets t;
  const std::array<double, 4> se{{0.1, 0.2, 0.05, 0.3}};
  for (std::size_t k = 0; k < 4; ++k)
    {
      t.control[k] = t.gsk101[k] = {10, 1.0, se[k]};
      for (std::size_t j = 0; j < 4; ++j)
        t.control_covariance[k][j] = t.gsk101_covariance[k][j] = k == j ? se[k] * se[k] : 0.0;
    }
  t.control_covariance[0][1] = t.control_covariance[1][0] = 0.8 * se[0] * se[1];
  t.control_covariance[2][3] = t.control_covariance[3][2] = 0.5 * se[2] * se[3];
  t.has_covariance = true;
  const MetricValues control{{1.5, 0.4, 0.9, 0.2}}, gsk101{{1.0, 0.3, 0.8, 0.1}};
  for (const bool correlated : {true, false})
    {
      t.correlated = correlated;
      std::mt19937_64 random(7);
      const int n = 20000;
      std::array<double, 4> mean{};
      std::array<std::array<double, 4>, 4> product{};
      std::vector<GrowthTargets> drawn;
      for (int b = 0; b < n; ++b)
        {
          const GrowthTargets y = draw_targets(t, control, gsk101, random);
          EXPECT_EQ(y.control[2].se, se[2]);
          for (std::size_t k = 0; k < 4; ++k)
            {
              mean[k] += y.control[k].mean / n;
              for (std::size_t j = 0; j < 4; ++j)
                product[k][j] += (y.control[k].mean - control[k]) * (y.control[j].mean - control[j]) / n;
            }
        }
      for (std::size_t k = 0; k < 4; ++k)
        {
          EXPECT_NEAR(mean[k], control[k], 4 * se[k] / std::sqrt(double(n)));
          EXPECT_NEAR(product[k][k], se[k] * se[k], 0.04 * se[k] * se[k]);
        }
      const double r01 = product[0][1] / (se[0] * se[1]), r23 = product[2][3] / (se[2] * se[3]);
      EXPECT_NEAR(r01, correlated ? 0.8 : 0.0, 0.03) << (correlated ? "correlated" : "diagonal");
      EXPECT_NEAR(r23, correlated ? 0.5 : 0.0, 0.03);
    }
}

TEST(HypothesisComparison, OnlyFitsOfTheSameObservationsCompare)
{
  try
    {
      rank_hypotheses({score("a", 1, {"k_b", "k_m"}), score("b", 1, {"k_b", "k_m"}, "base", 4)});
      FAIL() << "no error";
    }
  catch (const InputError &e)
    {
      EXPECT_STREQ(e.what(), "hypotheses 'a' and 'b' are fitted to 8 and 4 observations: only fits of the same "
                             "observations compare");
    }
}

TEST(HypothesisFile, ListsAreReadOrRefusedNamingTheLine)
{
  const std::string prm = write_list("gamma2.prm", "subsection Growth\n  set mechanical exponent = 2\nend\n");
  const std::string good = write_list("good.hypotheses", "# name config free\npaper - k_b,k_m\n\n"
                                                         "gamma-2 gamma2.prm k_b,k_m,alpha  # steeper\n");
  const std::vector<Hypothesis> list = read_hypotheses(good);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].name, "paper");
  EXPECT_TRUE(list[0].configuration.empty());
  EXPECT_EQ(list[1].configuration, prm);
  EXPECT_EQ(list[1].free, (std::vector<std::string>{"k_b", "k_m", "alpha"}));

  const std::string two = write_list("two.hypotheses", "paper -\n");
  EXPECT_EQ(error_of(two), two + ":1: expected NAME CONFIGURATION FREE (3 columns), found 2");
  const std::string twice = write_list("twice.hypotheses", "a - k_b,k_m\na - k_b,k_m\n");
  EXPECT_EQ(error_of(twice), twice + ":2: the name 'a' is given twice");
  const std::string missing = write_list("missing.hypotheses", "a none.prm k_b,k_m\n");
  EXPECT_EQ(error_of(missing), missing + ":1: no configuration file " + testing::TempDir() + "none.prm");
  const std::string name = write_list("name.hypotheses", "a/b - k_b,k_m\n");
  EXPECT_EQ(error_of(name), name + ":1: the name 'a/b' may hold only letters, digits, '-' and '_'");
  const std::string empty = write_list("empty.hypotheses", "# nothing\n");
  EXPECT_EQ(error_of(empty), empty + ": no hypothesis (one per line: NAME CONFIGURATION FREE)");
}
