#include "inverse/humerus/GrowthObjective.h"

#include <cmath>

namespace jointcal
{
  std::vector<ChiSquareTerm> chi_square_terms(const GrowthObjective objective, const MetricValues &control,
                                              const MetricValues &gsk101, const GrowthTargets &t,
                                              const MapMisfit &maps)
  {
    std::vector<ChiSquareTerm> terms;
    for (std::size_t k = 0; k < n_fitted_metrics; ++k)
      {
        const std::string &metric = fitted_metrics[k];
        const MetricTarget &c = t.control[k], &g = t.gsk101[k];
        if (objective == GrowthObjective::absolute)
          {
            terms.push_back({"control " + metric, control[k], c.mean, c.se});
            terms.push_back({"gsk101 " + metric, gsk101[k], g.mean, g.se});
          }
        else
          terms.push_back({"effect " + metric, control[k] - gsk101[k], c.mean - g.mean, std::hypot(c.se, g.se)});
      }
    if (t.map_term())
      {
        if (objective == GrowthObjective::absolute)
          {
            terms.push_back({"control map", maps.control, 0, t.map_noise});
            terms.push_back({"gsk101 map", maps.gsk101, 0, t.map_noise});
          }
        else
          terms.push_back({"effect map", maps.effect, 0, std::sqrt(2.0) * t.map_noise});
      }
    return terms;
  }

  double chi_square(const std::vector<ChiSquareTerm> &terms)
  {
    double sum = 0;
    for (const auto &t : terms)
      sum += t.value();
    return sum;
  }
} // namespace jointcal
