// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The finite-element indentation curve: the axisymmetric finite-strain biphasic model of
// IndentationScene run through a ramp and hold, its force sampled at output times and
// interpolated (monotone cubic) to any time.

#include "forward/BiphasicSolver.h"
#include "forward/MaterialParameters.h"
#include "forward/indentation/IndentationScene.h"

#include "forward/Words.h"

#include <vector>

namespace jointcal
{
  // The indentation models: the closed-form master curve (linear poroelastic, the ramp superposed)
  // and the axisymmetric finite-strain FE model.
  enum class IndentationModelKind
  {
    closed_form,
    fe
  };
  inline const Words<IndentationModelKind> &indentation_models()
  {
    static const Words<IndentationModelKind> words{{"closed-form", IndentationModelKind::closed_form}, {"fe", IndentationModelKind::fe}};
    return words;
  }

  struct IndentationFeOptions
  {
    IndentationGeometry geometry;
    double time_step = 0.5;        // first step [s]; adaptive from there
    double max_time_step = 10.0;   // [s]
    unsigned int ramp_outputs = 40, hold_outputs = 40; // force samples (hold: geometric spacing)
    double contact_penalty = 30;   // ε = this × (λ + 2μ) / (contact element size)
    bool verbose = false;
    void validate() const; // throws InputError naming the option
  };

  struct IndentationForceCurve
  {
    std::vector<double> time_s, force_nN; // from contact (t = 0); force on the indenter
    SolverStatistics statistics;
    unsigned int dofs = 0;
    double seconds = 0;
    double force_at(double t) const;      // monotone cubic interpolation; 0 before contact
  };

  // history: contact at t = 0 (its contact_time_s is ignored); hold_s after the ramp.
  IndentationForceCurve fe_indentation_curve(const MaterialParameters &material, const RampHoldHistory &history,
                                             double hold_s, const IndentationFeOptions &options);
} // namespace jointcal
