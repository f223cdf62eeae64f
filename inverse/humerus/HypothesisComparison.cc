// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/humerus/HypothesisComparison.h"

#include "forward/io/InputError.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace jointcal
{
  namespace
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();

    double chi2_tail(const double x, const double dof)
    {
      return boost::math::cdf(boost::math::complement(boost::math::chi_squared(dof), std::max(x, 0.0)));
    }

    bool contains(const std::vector<std::string> &names, const std::string &name)
    {
      return std::find(names.begin(), names.end(), name) != names.end();
    }

    // The test of the parameters `alt` adds to `null` (the same configuration, null.free ⊂ alt.free).
    NestedTest nested_test(const HypothesisScore &null, const HypothesisScore &alt)
    {
      NestedTest t;
      t.null = null.name, t.alternative = alt.name;
      for (const auto &p : alt.free)
        if (!contains(null.free, p))
          t.added.push_back(p);
      const double m = double(t.added.size());
      t.delta_chi2 = null.chi2 - alt.chi2;
      t.boundary = t.added.size() == 1 && contains(alt.on_bound, t.added[0]);
      t.likelihood_ratio_p = t.boundary ? (t.delta_chi2 > 0 ? 0.5 * chi2_tail(t.delta_chi2, 1) : 1.0)
                                        : chi2_tail(t.delta_chi2, m);
      const int nu = alt.degrees_of_freedom();
      t.dispersion = nu > 0 ? alt.chi2 / nu : nan;
      if (nu > 0 && alt.chi2 > 0)
        {
          t.scaled_f = (std::max(t.delta_chi2, 0.0) / m) / t.dispersion;
          t.scaled_f_p = boost::math::cdf(boost::math::complement(boost::math::fisher_f(m, nu), t.scaled_f));
        }
      else
        t.scaled_f = t.scaled_f_p = nan;
      std::ostringstream r;
      r.precision(3);
      if (t.delta_chi2 < -1e-6 * std::max(1.0, null.chi2))
        r << "no test: the search of '" << alt.name << "' ended above the minimum of '" << null.name
          << "', which it contains (more --local-evaluations)";
      else if (nu > 0 && t.dispersion > 2)
        r << "read the scaled F: chi2/nu = " << t.dispersion << " of '" << alt.name
          << "' says the residuals exceed the stated errors, which the likelihood ratio would count as evidence";
      else
        r << "read the likelihood ratio" << (t.boundary ? " (the mixture 1/2 chi2_0 + 1/2 chi2_1: the null sits on "
                                                         "the bound of '" + t.added[0] + "')"
                                                      : "");
      t.reading = r.str();
      return t;
    }
  } // namespace

  bool nests(const std::string &null_configuration, const std::vector<std::string> &null_free,
             const std::string &alternative_configuration, const std::vector<std::string> &alternative_free)
  {
    return null_configuration == alternative_configuration && null_free.size() < alternative_free.size() &&
           std::all_of(null_free.begin(), null_free.end(), [&](const auto &p) { return contains(alternative_free, p); });
  }

  double HypothesisScore::aic() const { return chi2 + 2.0 * parameters(); }

  double HypothesisScore::aicc() const
  {
    const double k = parameters(), n = observations;
    return n - k - 1 > 0 ? aic() + 2 * k * (k + 1) / (n - k - 1) : nan;
  }

  double HypothesisScore::bic() const { return chi2 + parameters() * std::log(double(observations)); }

  double HypothesisScore::p_value() const
  {
    return degrees_of_freedom() > 0 ? chi2_tail(chi2, degrees_of_freedom()) : nan;
  }

  HypothesisRanking rank_hypotheses(const std::vector<HypothesisScore> &scores)
  {
    HypothesisRanking r;
    r.scores = scores;
    for (std::size_t i = 0; i < scores.size(); ++i)
      {
        if (scores[i].observations != scores.front().observations)
          throw InputError("hypotheses '" + scores.front().name + "' and '" + scores[i].name + "' are fitted to " +
                           std::to_string(scores.front().observations) + " and " +
                           std::to_string(scores[i].observations) + " observations: only fits of the same "
                                                                    "observations compare");
        for (std::size_t j = 0; j < i; ++j)
          if (scores[j].name == scores[i].name)
            throw InputError("hypothesis '" + scores[i].name + "' is named twice");
      }
    const bool aicc = std::all_of(scores.begin(), scores.end(), [](const auto &s) { return std::isfinite(s.aicc()); });
    r.criterion = aicc ? "AICc" : "BIC";
    const auto criterion = [aicc](const HypothesisScore &s) { return aicc ? s.aicc() : s.bic(); };
    r.order.resize(scores.size());
    std::iota(r.order.begin(), r.order.end(), 0);
    std::stable_sort(r.order.begin(), r.order.end(),
                     [&](std::size_t a, std::size_t b) { return criterion(scores[a]) < criterion(scores[b]); });
    if (!scores.empty())
      {
        const double least = criterion(scores[r.order.front()]);
        double sum = 0;
        for (const auto &s : scores)
          {
            r.delta.push_back(criterion(s) - least);
            sum += std::exp(-0.5 * r.delta.back());
          }
        for (const double d : r.delta)
          r.weight.push_back(std::exp(-0.5 * d) / sum);
      }
    for (const auto &null : scores)
      for (const auto &alt : scores)
        if (nests(null.configuration, null.free, alt.configuration, alt.free))
          r.nested.push_back(nested_test(null, alt));
    return r;
  }
} // namespace jointcal
