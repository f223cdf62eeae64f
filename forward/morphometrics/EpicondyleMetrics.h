#pragma once
// MORPHOMETRICS.md step 9: the epicondyles and concavities of a surface map, chosen by side among
// the regions of steps 8 and 10 (MapRegions.h).
//
// Candidates are the regions of the feature's sign with an area of at least 0.05 R² that do not
// touch the proximal edge of the map; each feature is the candidate of largest area whose centroid
// lies in the feature's azimuth range: lateral epicondyle (0°, 180°), medial (−180°, 0°), anterior
// concavity (−90°, 90°), posterior concavity the rest (it crosses the seam θ = ±π).

#include "forward/morphometrics/MapRegions.h"
#include "forward/morphometrics/SurfaceMap.h"

#include <array>
#include <string>
#include <vector>

namespace jointcal
{
  struct Feature
  {
    std::string name;              // lateral_epicondyle, medial_epicondyle, anterior_concavity, posterior_concavity
    bool found = false;            // absent: area and volume 0
    MapRegion region;
  };

  // A region of the map and what step 9 made of it.
  struct RegionChoice
  {
    MapRegion region;
    bool candidate = false;        // area ≥ 0.05 R² and not touching the proximal edge
    std::string chosen_as;         // the feature it was chosen as; empty when none
  };

  struct EpicondyleMetrics
  {
    std::vector<Feature> features; // in the order of `name`s above
    std::vector<RegionChoice> regions; // every region found: +0.2 then −0.2, each by decreasing area
    const Feature &feature(const std::string &name) const;
  };

  constexpr double minimum_candidate_area = 0.05; // [R²], step 9

  EpicondyleMetrics epicondyle_metrics(const SurfaceMap &map, double level = 0.2);

  // The four metrics the growth fit compares with the measured limbs, in this order: lateral and
  // medial epicondyle, area [R²] and volume [R³] of each.
  constexpr std::size_t n_fitted_metrics = 4;
  using MetricValues = std::array<double, n_fitted_metrics>;
  extern const std::array<std::string, n_fitted_metrics> fitted_metrics;
  // Their values on a map's metrics (a feature not found counts as area and volume 0).
  MetricValues fitted_metric_values(const EpicondyleMetrics &m);
} // namespace jointcal
