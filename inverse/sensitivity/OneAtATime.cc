// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/OneAtATime.h"

#include <algorithm>
#include <cmath>

namespace jointcal
{
  std::vector<std::vector<double>> oat_points(const std::vector<ParameterRange> &ranges, const unsigned int K)
  {
    std::vector<double> nominal;
    for (const auto &r : ranges)
      nominal.push_back(r.nominal);
    std::vector<std::vector<double>> points;
    for (std::size_t i = 0; i < ranges.size(); ++i)
      for (unsigned int k = 0; k < K; ++k)
        {
          points.push_back(nominal);
          points.back()[i] = ranges[i].value(K > 1 ? double(k) / (K - 1) : 0.5);
        }
    return points;
  }

  std::vector<ParameterIndices> oat_swings(const DesignOutputs &d, const unsigned int p, const unsigned int K,
                                           const std::vector<ReportedObservable> &observables)
  {
    std::vector<ParameterIndices> result;
    for (const auto &o : observables)
      {
        ParameterIndices indices;
        for (unsigned int i = 0; i < p; ++i)
          {
            // A curve's swing: the largest over its times.
            IndexEstimate swing;
            for (const std::size_t c : o.columns)
              {
                double low = INFINITY, high = -INFINITY;
                for (unsigned int k = 0; k < K; ++k)
                  if (d.valid[i * K + k])
                    low = std::min(low, d.outputs[i * K + k][c]), high = std::max(high, d.outputs[i * K + k][c]);
                if (high >= low && !(high - low <= swing.value))
                  swing.value = high - low, swing.lower95 = low, swing.upper95 = high;
              }
            indices["swing"].push_back(swing);
          }
        result.push_back(indices);
      }
    return result;
  }
} // namespace jointcal
