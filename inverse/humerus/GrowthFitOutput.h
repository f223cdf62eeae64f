// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The growth fit's outputs: the printed report, the HDF5 result (inputs, cycles, every
// evaluation, estimates with the χ² breakdown, the χ² map, the profiles, the predicted maps and,
// when given, the measured mean maps with their differences) and the JSON summary.

#include "inverse/humerus/GrowthFit.h"
#include "inverse/humerus/LoadFit.h"
#include "inverse/humerus/ResponseCycles.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace jointcal
{
  struct GrowthFitInputs
  {
    std::string command_line, mesh, configuration, mean_maps; // mean_maps: heatmap_means.h5 or empty
    std::string supports, drainage;                            // of the humerus scene
    GrowthTargets targets;
    GrowthModelSettings model;
    GrowthFitOptions options;
    double reference_kb = 0, reference_km = 0, permeability_um2 = 0;
    std::string permeability_source;
    std::vector<CycleSummary> cycles;
    nlohmann::json resolved; // the resolved inputs (the journal's identity)
  };

  // RMS of predicted − measured map over the bins both have, per group (NaN without measured maps),
  // and the measured maps in the layout of the predicted ones (empty without them).
  struct MapDifference
  {
    double control = 0, gsk101 = 0;
    std::vector<double> measured_control, measured_gsk101;
  };
  MapDifference map_difference(const MeanMaps &measured, const GroupPrediction &p);

  // {"control": {FEATURE: {"centroid_azimuth_deg": …}}, "gsk101": …} of two maps (null where not found).
  nlohmann::json feature_azimuths(const std::vector<double> &control, const std::vector<double> &gsk101);

  void print_growth_fit(const GrowthFitInputs &in, const GrowthFitResult &r, const MapDifference &d, std::FILE *out);
  // loads: the load fit r was made at the fitted loading of (null: the configured loading only).
  void write_growth_fit_result(const std::string &file, const GrowthFitInputs &in, const GrowthFitResult &r,
                               const MapDifference &d, const LoadFitResult *loads = nullptr,
                               const LoadFitOptions *load_options = nullptr);
  nlohmann::json growth_fit_summary(const GrowthFitInputs &in, const GrowthFitResult &r, const MapDifference &d,
                                    const LoadFitResult *loads = nullptr, const LoadFitOptions *load_options = nullptr);
} // namespace jointcal
