// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The speed/accuracy study of the indentation scene: one ramp-hold curve computed at every
// fidelity level (the closed form and FE discretisations from coarse to a reference finer than
// any fit uses), each level's cost, its force error against the reference, and the bias in
// log10 K0 that error would cause in a peak-normalised fit.

#include "forward/MaterialParameters.h"
#include "forward/indentation/IndentationModel.h"
#include "forward/indentation/SphericalIndentation.h"

#include <string>
#include <vector>

namespace jointcal
{
  struct IndentationLevel
  {
    std::string name, description;
    bool fe = true;                   // false: the closed-form master curve
    IndentationFeOptions options;     // FE only
  };

  // closed-form, fe-coarse (4 µm), fe-default (the fit's: 2 µm, penalty 30), fe-fine (the bundled
  // data's generator: 1 µm, penalty 100, first step 0.25 s) and fe-reference (0.5 µm, 100, 0.125 s).
  std::vector<IndentationLevel> indentation_levels();

  struct IndentationLevelResult
  {
    IndentationLevel level;
    std::vector<double> force_nN;     // at IndentationTradeoff::time_s
    double seconds = 0;               // wall time of one curve
    unsigned int dofs = 0;
    double force_error = 0;           // max |F − F_ref| / F_ref(peak)
    double shape_error = 0;           // max |s F/F(peak) − F_ref/F_ref(peak)|, s the least-squares factor
    double log10_K0_bias = 0;         // of a peak-normalised fit of this level to the reference curve
  };

  struct IndentationTradeoff
  {
    MaterialParameters material;
    RampHoldHistory history;          // contact at t = 0
    double hold_s = 0;
    std::vector<double> time_s;       // comparison times, every 0.5 s from contact
    std::vector<IndentationLevelResult> levels; // the reference last
    // The cheapest level whose shape error is within tolerance (the reference if none is).
    const IndentationLevelResult &cheapest_within(double tolerance) const;
  };

  // The last level is the reference. progress: one line per curve on stderr.
  IndentationTradeoff indentation_tradeoff(const MaterialParameters &m, const RampHoldHistory &history, double hold_s,
                                           const std::vector<IndentationLevel> &levels, bool progress);
} // namespace jointcal
