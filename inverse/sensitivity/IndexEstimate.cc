// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/IndexEstimate.h"

#include <algorithm>
#include <cmath>

namespace jointcal
{
  IndexEstimate percentile_interval(const double value, std::vector<double> replicates)
  {
    IndexEstimate e;
    e.value = value;
    replicates.erase(std::remove_if(replicates.begin(), replicates.end(), [](double x) { return !std::isfinite(x); }),
                     replicates.end());
    if (replicates.size() < 2)
      return e;
    std::sort(replicates.begin(), replicates.end());
    const auto at = [&](const double q) {
      const double x = q * (replicates.size() - 1);
      const std::size_t k = std::size_t(x);
      return k + 1 < replicates.size() ? replicates[k] + (x - k) * (replicates[k + 1] - replicates[k]) : replicates[k];
    };
    e.lower95 = at(0.025), e.upper95 = at(0.975);
    return e;
  }
} // namespace jointcal
