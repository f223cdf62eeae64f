// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The fit of the joint loading besides the growth rates: `fit-growth --free k_b,k_m,NAME,...` with
// load parameters (forward/humerus/HumerusLoading.h) among the names. A loading is scored by the
// least χ² over the rates at it (fit_growth on the response at that loading, level a), so the outer
// search minimises the profile of χ² over (k_b, k_m): DIRECT-L over the load parameters' anatomical
// ranges, then a local search from its best (BOBYQA; COBYLA for one parameter). Then the profile of
// χ² along each free load parameter (the other load parameters minimised by COBYLA), its 95 % set,
// the likelihood-ratio test of the added parameters against the configured loading (nested: the
// configured values lie in the ranges), and the full rate fits (map, profiles) at both loadings.
// Every cycle and rate evaluation is journaled with its loading, so a resumed fit repeats neither.

#include "forward/humerus/HumerusLoading.h"
#include "inverse/humerus/GrowthFit.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace jointcal
{
  struct FreeLoadParameter
  {
    const LoadParameter *parameter;
    double lower, upper; // the search range, within the parameter's anatomical range
  };

  // The free load parameters of `--free`: "k_b" and "k_m" (both required), "alpha" (the growth
  // fit's, skipped here), then load parameters, each once, searched over the range anatomy allows at the configured loading (LoadParameter::range);
  // InputError naming the one that is not, or whose configured value is outside its range.
  std::vector<FreeLoadParameter> free_load_parameters(const std::vector<std::string> &names,
                                                      const HumerusLoading &configured);

  struct LoadFitOptions
  {
    std::vector<FreeLoadParameter> free;
    unsigned int global_evaluations = 12;  // loadings, DIRECT-L
    unsigned int local_evaluations = 8;    // loadings, BOBYQA or COBYLA
    unsigned int profile_points = 5;       // per free load parameter; 0: no profiles
    unsigned int profile_evaluations = 6;  // loadings per profile point when other load parameters are free
    bool progress = true;

    void validate() const;
    // The most loadings the fit evaluates: the configured one, the search and the profiles.
    unsigned int budget() const;
  };

  struct LoadEvaluation
  {
    std::vector<double> values;  // of the free load parameters, in their units
    double chi2 = std::numeric_limits<double>::quiet_NaN(); // least over the rates at this loading
    double log10_kb = 0, log10_km = 0;                      // where
    MapMisfit map{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                  std::numeric_limits<double>::quiet_NaN()};
    double seconds = 0;          // cycles and rate fit
    unsigned int cycles_run = 0; // cycles solved for it (0: all read back from the journal)
    std::string stage;           // configured | global | local | profile NAME
    std::string error;           // why the loading could not be scored; empty when it was
  };

  struct LoadProfile
  {
    std::vector<double> values, chi2, others; // others[k * (n_free − 1) + m]: where the others were
    ProfileLikelihood set;                    // 95 %: χ² ≤ χ²_min + 3.84
  };

  struct LoadFitResult
  {
    std::vector<LoadEvaluation> evaluations; // [0]: the configured loading
    std::size_t best = 0;
    std::vector<LoadProfile> profiles;       // one per free load parameter; empty without profiles
    HumerusLoading configured, fitted;
    GrowthFitResult configured_fit, fitted_fit; // the rates at each, with the map and profiles asked for
    double likelihood_ratio = 0;             // χ²(configured) − χ²(fitted), χ² with n_free degrees under H0
    double likelihood_ratio_p = 1;
    unsigned int degrees_of_freedom = 0;     // of χ²(fitted): terms − 2 − n_free
    double p_value = 0;                      // of χ²(fitted) with them
    std::string global_termination, local_termination;
    unsigned int failed = 0;
    std::vector<std::string> findings;
    double seconds = 0;

    unsigned int cycles_solved() const
    {
      unsigned int n = 0;
      for (const auto &e : evaluations)
        n += e.cycles_run;
      return n;
    }
  };

  // The model of the response at a loading (its cycles run or read back); cycles_run: how many it solved.
  using ModelAtLoading = std::function<GrowthModel(const HumerusLoading &, unsigned int &cycles_run)>;

  // seconds_per_loading: the measured wall time of one loading's two cycles, for the stated budget.
  LoadFitResult fit_loading(const HumerusLoading &configured, const ModelAtLoading &model_at,
                            const GrowthTargets &targets, const GrowthFitOptions &rates, const LoadFitOptions &options,
                            double seconds_per_loading, EvaluationJournal *journal);
} // namespace jointcal
