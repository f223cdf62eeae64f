// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// What the growth fit aims at: the means and standard errors of the four epicondyle metrics of the
// control and GSK101 groups, from a per-limb morphometrics table (summarised as `jointcal stats`
// does) or from a group summary table (columns group, metric, unit, n, mean, sd, se), such as
// configs/growth-targets.csv, the embedded default.

#include "forward/Words.h"
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "inverse/humerus/MeanMaps.h"

#include <array>
#include <string>

namespace jointcal
{
  // The sampling unit of a standard error: each limb a sample, or each animal (its left and right
  // limbs averaged).
  enum class SampleUnit
  {
    limb,
    animal
  };
  inline const Words<SampleUnit> &sample_units()
  {
    static const Words<SampleUnit> words{{"limb", SampleUnit::limb}, {"animal", SampleUnit::animal}};
    return words;
  }

  struct MetricTarget
  {
    unsigned int n = 0;
    double mean = 0, se = 0; // [R²] areas, [R³] volumes
  };

  // The covariance of a group's four means (the limbs' sample covariance / n), in the order of
  // fitted_metrics [R⁴, R⁵, R⁶].
  using MetricCovariance = std::array<std::array<double, n_fitted_metrics>, n_fitted_metrics>;

  struct GrowthTargets
  {
    std::array<MetricTarget, n_fitted_metrics> control, gsk101; // in the order of fitted_metrics
    std::string source;                   // where they came from
    SampleUnit unit = SampleUnit::limb;   // of the standard errors

    // From a per-limb table: each group's covariance of the means (its diagonal the SE²). A group
    // summary table has none. With `correlated`, χ² weighs each group's metric residuals by it.
    MetricCovariance control_covariance{}, gsk101_covariance{};
    bool has_covariance = false, correlated = false;

    // The map term (GrowthObjective.h): the measured mean maps, the stated noise σ [R] of a map's
    // RMS misfit (0: no map term) and the height Y [R] from which bins count (0: all; 3: the cap).
    MeanMaps maps;
    double map_noise = 0, map_from_height = 0;
    bool map_term() const { return map_noise > 0; }
  };

  GrowthTargets read_growth_targets(const std::string &file, SampleUnit unit);
  GrowthTargets embedded_growth_targets(SampleUnit unit);
} // namespace jointcal
