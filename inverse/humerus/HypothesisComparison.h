// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The comparison of growth hypotheses fitted to the same observations (`jointcal compare`): each
// scored by its least χ² (known variances, so −2 ln L = χ² + const), penalised for its free
// parameters k over n observations,
//   AIC = χ² + 2k,  AICc = AIC + 2k(k + 1)/(n − k − 1),  BIC = χ² + k ln n,
// ranked by AICc with Akaike weights w_i = exp(−Δ_i/2)/Σ_j exp(−Δ_j/2), Δ_i = AICc_i − min AICc;
// and, for each nested pair (the same configuration, the null's free parameters among the
// alternative's), the tests of the added parameters:
//   likelihood ratio  Δχ² = χ²_null − χ²_alt ~ χ²_m (m added parameters, all interior under the null),
//   boundary mixture  ½χ²_0 + ½χ²_1 when the one added parameter sits on its bound under the null
//                     (α = 0: the paper's GSK101 group has no mechanosensitivity),
//   scaled F          F = (Δχ²/m)/(χ²_alt/ν_alt) ~ F(m, ν_alt), to read when χ²_alt/ν_alt ≫ 1: the
//                     residual scatter then exceeds the stated standard errors, and the likelihood
//                     ratio would count that excess as evidence.

#include <string>
#include <vector>

namespace jointcal
{
  struct HypothesisScore
  {
    std::string name;
    std::string configuration;          // what makes two hypotheses the same model up to free parameters
    std::vector<std::string> free;      // its free parameters, by name
    std::vector<std::string> on_bound;  // those whose null value (the configured one) is a bound of their range
    double chi2 = 0;
    unsigned int observations = 0;      // n: the χ² terms

    unsigned int parameters() const { return unsigned(free.size()); }
    int degrees_of_freedom() const { return int(observations) - int(parameters()); }
    double aic() const;
    double aicc() const;                // NaN when n − k − 1 ≤ 0
    double bic() const;
    double p_value() const;             // of χ² with n − k degrees of freedom; NaN without any
  };

  struct NestedTest
  {
    std::string null, alternative;
    std::vector<std::string> added;     // the alternative's extra free parameters
    double delta_chi2 = 0;              // χ²_null − χ²_alt (≥ 0 when the searches found their minima)
    double likelihood_ratio_p = 0;      // χ²_m, or the boundary mixture
    bool boundary = false;              // the mixture was used
    double scaled_f = 0, scaled_f_p = 0; // NaN without residual degrees of freedom
    double dispersion = 0;              // χ²_alt/ν_alt
    std::string reading;                // which test to read, and why
  };

  struct HypothesisRanking
  {
    std::vector<HypothesisScore> scores;  // in the given order
    std::vector<std::size_t> order;       // indices into scores, best AICc first (BIC where AICc is undefined)
    std::vector<double> delta, weight;    // per score: criterion − its least; exp(−Δ/2)/Σ (Akaike weights)
    std::vector<NestedTest> nested;
    std::string criterion;                // "AICc" or "BIC"
  };

  // Whether the null is nested in the alternative: the same configuration, fewer free parameters,
  // each of them among the alternative's.
  bool nests(const std::string &null_configuration, const std::vector<std::string> &null_free,
             const std::string &alternative_configuration, const std::vector<std::string> &alternative_free);

  // InputError when two hypotheses share a name or observation counts differ.
  HypothesisRanking rank_hypotheses(const std::vector<HypothesisScore> &scores);
} // namespace jointcal
