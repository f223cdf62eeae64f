// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal fit-growth`: the NLopt fit of (k_b, k_m[, α] and load parameters) to the control and GSK101 group means of the
// epicondyle metrics (GrowthFit), with its report, HDF5 result, JSON summary and figure.

#include "forward/humerus/HumerusCycleScene.h"
#include "inverse/humerus/GrowthFit.h"
#include "inverse/humerus/GrowthFitRun.h"
#include "inverse/humerus/LoadFit.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace jointcal
{
  struct FitGrowthSettings
  {
    HumerusCycleParameters scene;
    GrowthModelSettings model;
    GrowthFitOptions fit;
    std::string targets, config, permeability_from, mean_maps;
    SampleUnit se_unit = SampleUnit::limb;
    std::vector<double> kb_range, km_range;           // [1/s], [1/(kPa·s)]; empty: the defaults
    std::vector<std::string> free{"k_b", "k_m"};      // the rates, then alpha and any load parameters
    LoadFitOptions loads;                             // the search over the free load parameters
    std::vector<unsigned int> load_evaluations;       // DIRECT-L, local; empty: the defaults
    double map_noise = 0, map_from = 0;               // the map term's σ [R] (0: none) and its height [R]
    std::optional<double> reference_kb, reference_km; // rates of the response cycles; unset: the configuration's
    std::string output = "growth-fit.h5", summary, figure = "growth-fit.png";
    bool correlated = false;                          // χ² with the metrics' covariance
    bool resume = false, quiet = false;
  };

  int run_fit_growth(FitGrowthSettings s);
  std::string growth_fit_journal(const FitGrowthSettings &s); // OUTPUT.journal
  void add_fit_growth_command(CLI::App &app, int &status);

  // What `fit-growth` and `compare` share: the options of one growth fit (all but --free and the
  // output files), the targets they name and the request of a fit journaled in `journal`.
  void add_growth_fit_options(CLI::App &command, FitGrowthSettings &s);
  GrowthTargets growth_fit_targets(const FitGrowthSettings &s);
  GrowthFitRequest growth_fit_request(FitGrowthSettings s, const std::string &journal);
} // namespace jointcal
