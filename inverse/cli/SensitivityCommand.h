// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal sensitivity SCENE`: local elasticities with the Fisher information, one-at-a-time
// sweeps, Morris screening or Sobol' indices of a scene's observables over parameter ranges.

#include "forward/humerus/HumerusCycleScene.h"
#include "forward/indentation/IndentationModel.h"
#include "forward/humerus/GrowthModel.h"
#include "inverse/sensitivity/SensitivityAnalysis.h"

#include <CLI/CLI.hpp>

#include <string>

namespace jointcal
{
  struct SensitivitySettings
  {
    std::string scene, level, parameters, config;
    SensitivityOptions options;
    double hold_s = 60;                       // indentation
    IndentationFeOptions fe;                  // indentation, level fe
    HumerusCycleParameters humerus;           // humerus
    GrowthModelSettings model;                // humerus
    double reference_kb = 2e-5, reference_km = 1e-5;
    std::string output = "sensitivity.h5", summary, report;
    bool resume = false, quiet = false;
  };

  // Runs the analysis and writes its files (rank 0); 0 when complete, 3 when the time limit stopped it.
  int run_sensitivity_command(SensitivitySettings s);
  void add_sensitivity_command(CLI::App &app, int &status);
} // namespace jointcal
