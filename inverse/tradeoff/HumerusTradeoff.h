// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The speed/accuracy study of the humerus growth levels (docs/design.md, Fidelity levels): at one (k_b, k_m) — a fit's
// estimate or given rates — the shape metrics of both groups at level (a) extrapolated, (b) grown
// equilibrium and (c) growth epochs, each level's cost, and its differences from the most
// faithful level computed, absolute and in units of the measured standard errors.

#include "forward/humerus/HumerusCycleScene.h"
#include "forward/humerus/GrowthModel.h"
#include "inverse/humerus/GrowthTargets.h"
#include "forward/humerus/HumerusConfiguration.h"

#include <string>
#include <vector>

namespace jointcal
{
  struct HumerusLevelResult
  {
    std::string level;                  // extrapolated | equilibrium | epochs
    MetricValues control{}, gsk101{};
    double seconds = 0;                 // of both shapes (levels a and b: after the shared response cycles)
    double largest_difference_se = 0;   // max over metrics and groups of |Δ|/SE against the reference level
  };

  struct HumerusTradeoff
  {
    double kb = 0, km = 0, response_seconds = 0; // the three response cycles of levels (a) and (b)
    std::vector<HumerusLevelResult> levels;      // the reference (most faithful) last
  };

  HumerusTradeoff humerus_tradeoff(const HumerusCycleParameters &scene, const HumerusConfiguration &c,
                                   const GrowthModelSettings &model, const std::vector<GrowthFidelity> &levels,
                                   const GrowthTargets &targets, double kb, double km, bool progress);

} // namespace jointcal
