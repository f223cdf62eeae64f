// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal compare`: fits each growth hypothesis of a list (inverse/humerus/HypothesisFile.h) on
// the same targets and maps, each journaled and written as its own fit-growth result, and ranks
// them (inverse/humerus/HypothesisComparison.h): the printout, the HDF5 result and the JSON
// summary carry the same table.

#include "inverse/cli/FitGrowthCommand.h"
#include "inverse/humerus/NestedBootstrap.h"

#include <CLI/CLI.hpp>

#include <string>

namespace jointcal
{
  struct CompareSettings
  {
    FitGrowthSettings fit;      // the options every hypothesis's fit shares
    BootstrapOptions bootstrap; // of the nested tests of α = 0
    std::string hypotheses;
    // The journal of the base configuration's hypotheses that free no load parameter, read back
    // and extended (e.g. a fit-growth's OUTPUT.journal); empty: OUTPUT-STEM.NAME.journal of the first.
    std::string journal;
    std::string output = "compare.h5", summary, figure = "compare.png";
  };

  int run_compare(CompareSettings s);
  void add_compare_command(CLI::App &app, int &status);
} // namespace jointcal
