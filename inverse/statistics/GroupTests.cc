// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/statistics/GroupTests.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace jointcal
{
  Summary summarise(const std::vector<double> &x)
  {
    Summary s;
    s.n = unsigned(x.size());
    if (x.empty())
      return s;
    s.mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
    if (x.size() > 1)
      {
        double ss = 0;
        for (const double v : x)
          ss += (v - s.mean) * (v - s.mean);
        s.sd = std::sqrt(ss / (x.size() - 1));
        s.se = s.sd / std::sqrt(double(x.size()));
      }
    return s;
  }

  namespace
  {
    double polynomial(const std::vector<double> &c, double x) // c0 + c1 x + c2 x² + …
    {
      double v = 0;
      for (auto k = c.rbegin(); k != c.rend(); ++k)
        v = v * x + *k;
      return v;
    }

    std::size_t total_size(const std::vector<std::vector<double>> &groups)
    {
      std::size_t n = 0;
      for (const auto &g : groups)
        n += g.size();
      return n;
    }

    void require_groups(const std::vector<std::vector<double>> &groups, const char *test)
    {
      if (groups.size() < 2 || total_size(groups) <= groups.size())
        throw std::invalid_argument(std::string(test) + ": needs at least two groups and more values than groups");
      for (const auto &g : groups)
        if (g.empty())
          throw std::invalid_argument(std::string(test) + ": a group has no values");
    }
  } // namespace

  TestResult shapiro_wilk(std::vector<double> x)
  {
    const std::size_t n = x.size();
    if (n < 3 || n > 5000)
      throw std::invalid_argument("Shapiro-Wilk: needs 3 to 5000 values, got " + std::to_string(n));
    std::sort(x.begin(), x.end());
    if (x.back() - x.front() <= 1e-14 * std::max(std::abs(x.front()), std::abs(x.back())))
      throw std::invalid_argument("Shapiro-Wilk: all values are equal");
    const boost::math::normal normal;

    // Royston (1995): coefficients a_i from the normal scores m_i, with polynomial corrections of
    // the two largest.
    std::vector<double> m(n), a(n);
    for (std::size_t i = 0; i < n; ++i)
      m[i] = boost::math::quantile(normal, (i + 1 - 0.375) / (n + 0.25));
    const double mm = std::inner_product(m.begin(), m.end(), m.begin(), 0.0), u = 1 / std::sqrt(double(n));
    if (n == 3)
      a[2] = std::sqrt(0.5);
    else
      {
        const double an = polynomial({m[n - 1] / std::sqrt(mm), 0.221157, -0.147981, -2.071190, 4.434685, -2.706056}, u);
        double phi;
        std::size_t corrected = 1;
        if (n > 5)
          {
            const double an1 =
              polynomial({m[n - 2] / std::sqrt(mm), 0.042981, -0.293762, -1.752461, 5.682633, -3.582633}, u);
            phi = (mm - 2 * m[n - 1] * m[n - 1] - 2 * m[n - 2] * m[n - 2]) / (1 - 2 * an * an - 2 * an1 * an1);
            a[n - 2] = an1;
            corrected = 2;
          }
        else
          phi = (mm - 2 * m[n - 1] * m[n - 1]) / (1 - 2 * an * an);
        a[n - 1] = an;
        for (std::size_t i = n / 2; i < n - corrected; ++i)
          a[i] = m[i] / std::sqrt(phi);
      }
    for (std::size_t i = 0; i < n / 2; ++i)
      a[i] = -a[n - 1 - i];
    if (n % 2)
      a[n / 2] = 0;

    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
    double numerator = 0, ss = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        numerator += a[i] * x[i];
        ss += (x[i] - mean) * (x[i] - mean);
      }
    TestResult r;
    r.statistic = std::min(1.0, numerator * numerator / ss);
    const double W = r.statistic;
    if (n == 3)
      r.p = std::max(0.0, 6 / M_PI * (std::asin(std::sqrt(W)) - std::asin(std::sqrt(0.75))));
    else
      {
        // Normalising transformation of W and its mean and SD (Royston 1995).
        double w, mu, sigma;
        if (n <= 11)
          {
            const double gamma = -2.273 + 0.459 * n;
            w = -std::log(gamma - std::log1p(-W));
            mu = polynomial({0.5440, -0.39978, 0.025054, -6.714e-4}, double(n));
            sigma = std::exp(polynomial({1.3822, -0.77857, 0.062767, -0.0020322}, double(n)));
          }
        else
          {
            const double ln = std::log(double(n));
            w = std::log1p(-W);
            mu = polynomial({-1.5861, -0.31082, -0.083751, 0.0038915}, ln);
            sigma = std::exp(polynomial({-0.4803, -0.082676, 0.0030302}, ln));
          }
        r.p = boost::math::cdf(boost::math::complement(normal, (w - mu) / sigma));
      }
    return r;
  }

  TestResult one_way_anova(const std::vector<std::vector<double>> &groups)
  {
    require_groups(groups, "one-way ANOVA");
    const std::size_t N = total_size(groups), k = groups.size();
    double grand = 0;
    for (const auto &g : groups)
      grand += std::accumulate(g.begin(), g.end(), 0.0);
    grand /= N;
    double between = 0, within = 0;
    for (const auto &g : groups)
      {
        const double mean = std::accumulate(g.begin(), g.end(), 0.0) / g.size();
        between += g.size() * (mean - grand) * (mean - grand);
        for (const double v : g)
          within += (v - mean) * (v - mean);
      }
    TestResult r;
    r.df1 = double(k - 1);
    r.df2 = double(N - k);
    r.statistic = (between / r.df1) / (within / r.df2);
    r.p = within > 0 ? boost::math::cdf(boost::math::complement(boost::math::fisher_f(r.df1, r.df2), r.statistic))
                     : (between > 0 ? 0.0 : 1.0);
    return r;
  }

  TestResult kruskal_wallis(const std::vector<std::vector<double>> &groups)
  {
    require_groups(groups, "Kruskal-Wallis");
    // Mid-ranks of the pooled values.
    std::vector<std::pair<double, std::size_t>> pooled;
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (const double v : groups[g])
        pooled.push_back({v, g});
    std::sort(pooled.begin(), pooled.end());
    const double N = double(pooled.size());
    std::vector<double> rank_sum(groups.size(), 0.0);
    double ties = 0; // Σ (t³ − t) over groups of ties
    for (std::size_t i = 0; i < pooled.size();)
      {
        std::size_t j = i;
        while (j < pooled.size() && pooled[j].first == pooled[i].first)
          ++j;
        const double t = double(j - i), rank = 0.5 * (i + 1 + j);
        ties += t * t * t - t;
        for (std::size_t k = i; k < j; ++k)
          rank_sum[pooled[k].second] += rank;
        i = j;
      }
    double H = 0;
    for (std::size_t g = 0; g < groups.size(); ++g)
      H += rank_sum[g] * rank_sum[g] / groups[g].size();
    H = 12 / (N * (N + 1)) * H - 3 * (N + 1);
    const double correction = 1 - ties / (N * N * N - N);
    TestResult r;
    r.df1 = double(groups.size() - 1);
    r.statistic = correction > 0 ? H / correction : 0.0;
    r.p = correction > 0 ? boost::math::cdf(boost::math::complement(boost::math::chi_squared(r.df1), r.statistic)) : 1.0;
    return r;
  }
} // namespace jointcal
