// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// One-at-a-time sweeps: each parameter in turn at K evenly spaced points of its range (on its
// scale), the others at their nominal values; K p evaluations. Reported per parameter: the swing,
// the largest minus the least value of the observable over the sweep (the tornado's bar), with
// the least and largest as its bounds; the sweeps themselves go to the result's `oat` group.

#include "inverse/sensitivity/IndexEstimate.h"
#include "inverse/sensitivity/ParameterRange.h"

namespace jointcal
{
  std::vector<std::vector<double>> oat_points(const std::vector<ParameterRange> &ranges, unsigned int points_per_parameter);

  std::vector<ParameterIndices> oat_swings(const DesignOutputs &d, unsigned int parameters,
                                           unsigned int points_per_parameter,
                                           const std::vector<ReportedObservable> &observables);
} // namespace jointcal
