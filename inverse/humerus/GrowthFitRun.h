// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// One growth fit from its request to its result: the configuration resolved (the embedded
// defaults, then each parameter file on top of the previous, then a fitted permeability), its
// response cycles run or read back from the journal, and the rates fitted (with α and any load
// parameters among the free ones). `fit-growth` runs one; `compare` one per hypothesis.

#include "forward/humerus/HumerusCycleScene.h"
#include "inverse/humerus/GrowthFitOutput.h"
#include "inverse/humerus/LoadFit.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace jointcal
{
  struct GrowthFitRequest
  {
    HumerusCycleParameters scene;
    GrowthModelSettings model;
    GrowthFitOptions fit;                             // its bounds; free_alpha is set from `free`
    LoadFitOptions loads;                             // the load search; its free parameters from `free`
    std::vector<std::string> configs;                 // .prm files, each on top of the previous
    std::string permeability_from;                    // a fit-permeability result (HDF5) or empty
    std::vector<std::string> free{"k_b", "k_m"};      // the rates, then alpha and any load parameters
    std::optional<double> reference_kb, reference_km; // rates of the response cycles; unset: the configuration's
    std::string journal;                              // the journal file
    bool resume = false, quiet = false;
  };

  struct GrowthFitRun
  {
    GrowthFitInputs in;
    GrowthFitResult fit;
    std::optional<LoadFitResult> loads; // with free load parameters
    LoadFitOptions load_options;        // as resolved (its free parameters)
    MapDifference maps;
    HumerusConfiguration configuration; // as resolved
    std::shared_ptr<const GrowthModel> model; // the fitted one; null when load parameters were free (one per loading)
  };

  // InputError for a request that cannot run (naming the option or file), before any cycle.
  GrowthFitRun run_growth_fit(GrowthFitRequest request, const GrowthTargets &targets);
} // namespace jointcal
