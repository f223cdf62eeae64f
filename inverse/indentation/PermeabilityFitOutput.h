// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// What a permeability fit leaves behind: the printed report, the HDF5 result (inputs, iterations,
// estimates, curves, profile) and the JSON summary (docs/design.md, Files).

#include "forward/io/RunRecord.h"
#include "inverse/indentation/PermeabilityFit.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace jointcal
{
  struct FitInputs
  {
    std::vector<std::string> files;  // data files, with their FNV-1a 64-bit hashes
    std::string configuration;       // the parameter-file text used (empty: embedded defaults)
    std::string command_line;
    std::string configuration_file; // its path (empty: embedded defaults)
    nlohmann::json resolved;        // the resolved starting material and model options
  };

  // An estimate's name as an HDF5 group name ('/' would nest groups: written as '|'), and back.
  std::string estimate_key(std::string name);
  std::string estimate_name(std::string key);

  // The segments, contact point, baseline and notes of a prepared curve.
  void print_curve_preparation(const IndentationCurve &c, std::FILE *out);
  void print_permeability_fit(const PermeabilityFitResult &r, const PermeabilityFitOptions &o, std::FILE *out);
  // The models fitted to the same curves, side by side, and which the data support.
  void print_model_comparison(const std::vector<ModelEvidence> &models, std::FILE *out);
  void write_permeability_fit_result(const std::string &file, const FitInputs &inputs, const PermeabilityFitOptions &o,
                                     const PermeabilityFitResult &r);
  // The summary's content (estimates with units and intervals, status, warnings); RunOutputs writes it.
  nlohmann::json permeability_fit_summary(const PermeabilityFitResult &r);
} // namespace jointcal
