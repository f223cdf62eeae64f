// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// One residual of an indentation curve, model − data at a data time, in units of the measured
// peak force. Peak-normalised (default): s·m(t)/m(t_peak) − d/d_peak, with a per-curve factor s
// near 1 that absorbs the noise of the measured peak; absolute: (m − d)/d_peak.

#include "inverse/indentation/IndentationCurve.h"

namespace jointcal
{
  template <typename T>
  T sample_residual(const T &model, const T &model_peak, const T &scale, double data_over_peak, double peak_nN,
                    bool absolute)
  {
    return absolute ? model / peak_nN - data_over_peak : scale * model / model_peak - data_over_peak;
  }
} // namespace jointcal
