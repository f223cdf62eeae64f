// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal fit-permeability CURVES.csv…`: read, fit, report, write the result, summary and figure.

#include "inverse/indentation/IndentationCurve.h"
#include "inverse/indentation/PermeabilityFit.h"

#include <CLI/CLI.hpp>

#include <string>
#include <optional>
#include <vector>

namespace jointcal
{
  struct FitPermeabilitySettings
  {
    std::vector<std::string> files;
    std::string metadata, config, output = "permeability-fit.h5", summary, figure = "permeability-fit.png";
    std::string free = "K0";
    std::string models = "poroelastic"; // solid models, comma-separated: several are compared
    std::string columns;                // time=NAME,depth=NAME,force=NAME (empty: from the header and data)
    bool free_given = false;
    double radius = 25;                 // [µm]
    std::optional<double> thickness;    // [µm]; unset: not stated (a half-space)
    std::size_t min_hold = 10;
    CurveCorrections corrections;
    PermeabilityFitOptions options;
    bool quiet = false, resume = false;
    bool each = false;                  // every curve on its own
    unsigned int threads = 0;           // --each: curves at once per rank (0: the cores, or 1 under MPI and FE)
    std::string table;                  // --each: CSV table (empty: OUTPUT with .csv)
    bool scan_given = false, profile_given = false; // else the model's defaults
  };

  // Exit status 0 on a converged fit.
  int run_fit_permeability(const FitPermeabilitySettings &s);
  void add_fit_permeability_command(CLI::App &app, int &status);
} // namespace jointcal
