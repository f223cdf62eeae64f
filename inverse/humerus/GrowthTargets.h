#pragma once
// What the growth fit aims at: the means and standard errors of the four epicondyle metrics of the
// control and GSK101 groups, from a per-limb morphometrics table (summarised as `jointcal stats`
// does) or from a group summary table (columns group, metric, unit, n, mean, sd, se), such as
// configs/growth-targets.csv, the embedded default.

#include <array>
#include <string>

namespace jointcal
{
  struct MetricTarget
  {
    unsigned int n = 0;
    double mean = 0, se = 0; // [R²] areas, [R³] volumes
  };

  struct GrowthTargets
  {
    static constexpr std::size_t n_metrics = 4;
    static const std::array<std::string, n_metrics> metrics; // lateral/medial epicondyle area and volume
    std::array<MetricTarget, n_metrics> control, gsk101;
    std::string source, unit; // where they came from; the sampling unit of the SE: limb | animal
  };

  // unit: limb (each limb a sample, the default) or animal (left and right limbs averaged).
  GrowthTargets read_growth_targets(const std::string &file, const std::string &unit);
  GrowthTargets embedded_growth_targets(const std::string &unit);
} // namespace jointcal
