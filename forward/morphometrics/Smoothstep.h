// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The ramp of the shape metrics' continuous weights (SurfaceMap's frame, EpicondyleMetrics' step 9).

#include <algorithm>

namespace jointcal
{
  // 0 below −1, 1 above 1, the cubic smoothstep 3s² − 2s³ of s = (x + 1)/2 between.
  inline double smoothstep(const double x)
  {
    const double s = std::clamp(0.5 * (x + 1), 0.0, 1.0);
    return s * s * (3 - 2 * s);
  }
} // namespace jointcal
