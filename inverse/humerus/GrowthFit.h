// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The NLopt fit of the growth rates (k_b, k_m) in log space (docs/design.md, Command line), and optionally of the
// treated group's mechanosensitivity α ∈ [0, 1] (k_m(GSK101) = α k_m): a global stage (DIRECT-L)
// over the bounds, then BOBYQA from its best point; then the χ² map over (k_b, k_m) (at the best α)
// and the profile of χ² along each parameter, which show what the data determine (docs/model.md (M31)–(M32): the
// floor of the absolute objective, the weakly identified k_b, the combination S·k_m/(1 + S·k_b·t_active)).
// Every evaluation goes through the journal, so a resumed fit repeats none.

#include "inverse/EvaluationJournal.h"
#include "inverse/ProfileLikelihood.h"
#include "forward/humerus/GrowthModel.h"
#include "inverse/humerus/GrowthObjective.h"

#include <limits>
#include <string>
#include <vector>

namespace jointcal
{
  struct GrowthFitOptions
  {
    GrowthObjective objective = GrowthObjective::absolute;
    double log10_kb_min = -7, log10_kb_max = -3;   // k_b bounds [1/s]
    double log10_km_min = -8, log10_km_max = -4;   // k_m bounds [1/(kPa·s)]
    unsigned int global_evaluations = 60;          // DIRECT-L
    unsigned int local_evaluations = 60;           // BOBYQA
    double tolerance_decades = 1e-3;               // both stages stop when steps are below this in log10
    double max_seconds = std::numeric_limits<double>::infinity(); // of the search (both stages)
    unsigned int map_points = 15;                  // per axis of the χ² map; 0: no map
    unsigned int profile_points = 15;              // per parameter profile; 0: no profiles
    bool free_alpha = false;                       // α free in [0, 1]; else the configuration's
    // Points (log10 k_b, log10 k_m[, α]) evaluated before the search, e.g. the optimum of a nested
    // hypothesis, so that the local stage starts from the best of them and the global stage's.
    std::vector<std::vector<double>> starts;
    bool progress = true;

    void validate() const;
  };

  struct GrowthEvaluation
  {
    double log10_kb = 0, log10_km = 0;
    double alpha = 0;              // the treated group's mechanosensitivity it was made with
    MetricValues control{}, gsk101{};
    MapMisfit map{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                  std::numeric_limits<double>::quiet_NaN()}; // [R]; NaN without measured maps
    double chi2 = std::numeric_limits<double>::quiet_NaN();
    double seconds = 0;
    std::string stage;             // global | local | map | profile k_b | profile k_m | profile combination | profile alpha
    std::string error;             // the forward model's message when it failed; empty when it did not
    bool resumed = false;          // read back from the journal
  };

  struct ProfilePoint
  {
    double value, chi2;          // the profiled quantity (log10 of a rate, or α), least χ² over the others
    std::vector<double> others;  // where: the other coordinates of its line (see GrowthFitResult)
  };

  struct GrowthFitResult
  {
    GrowthObjective objective = GrowthObjective::absolute;
    std::vector<GrowthEvaluation> evaluations;
    std::size_t best = 0;                        // index into evaluations
    std::vector<ChiSquareTerm> terms;            // at the best point
    unsigned int degrees_of_freedom = 0;         // terms − free parameters
    double p_value = 0;                          // of χ²_min with those degrees of freedom
    std::string global_termination, local_termination;
    unsigned int start_evaluations = 0, global_evaluations = 0, local_evaluations = 0, resumed = 0, failed = 0;

    std::vector<double> map_log10_kb, map_log10_km, map_chi2; // map_chi2[i * n_km + j]
    // The profiles; others: log10 k_m, log10 k_b and log10 k_b, then α when it is free; of α: log10 k_b, log10 k_m.
    std::vector<ProfilePoint> profile_kb, profile_km;
    std::vector<ProfilePoint> profile_combination;    // along log10 of the combination
    std::vector<ProfilePoint> profile_alpha;          // empty unless α is free
    ProfileLikelihood kb, km;                    // 95 % sets {χ² ≤ χ²_min + 3.84}: log10 [1/s], log10 [1/(kPa·s)]
    ProfileLikelihood alpha;                     // of α [-]
    bool free_alpha = false;
    unsigned int free_parameters() const { return free_alpha ? 3 : 2; }

    double combination = 0;                      // S·k_m/(1 + S·k_b·t_active) at the best point [1/(kPa·s)]
    ProfileLikelihood combination_set;           // its 95 % profile set, log10 [1/(kPa·s)]
    double combination_lower = 0, combination_upper = 0; // the ends of that set [1/(kPa·s)]
    double floor = 0;                            // absolute: least χ² of the GSK101 lateral terms seen
    double gsk101_lateral_area_max = 0;          // largest predicted GSK101 lateral area seen [R²]
    std::vector<std::string> findings;           // what the data do and do not determine
    GroupPrediction best_prediction;             // with the maps
    double seconds = 0;
  };

  // The search's coordinates of an evaluation: (log10 k_b, log10 k_m[, α when it is free]), as
  // GrowthFitOptions::starts takes them.
  std::vector<double> search_point(const GrowthEvaluation &e, bool free_alpha);

  // S·k_m/(1 + S·k_b·t_active): the control shape depends mainly on this (docs/model.md (M32)).
  double growth_combination(const GrowthModel &model, double kb, double km);

  // key: fields added to every evaluation's journal key besides (log10 k_b, log10 k_m), e.g. the
  // loading of a fit with free load parameters, whose journal holds the evaluations of many models.
  GrowthFitResult fit_growth(const GrowthModel &model, const GrowthTargets &targets, const GrowthFitOptions &options,
                             EvaluationJournal *journal, const nlohmann::json &key = nlohmann::json::object());
} // namespace jointcal
