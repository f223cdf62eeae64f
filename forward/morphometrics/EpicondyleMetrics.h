// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// docs/morphometrics.md step 9: the epicondyles and concavities of a surface map, chosen by side among
// the regions of steps 8 and 10 (MapRegions.h), by weights continuous in the map, so that a
// feature's area and volume are continuous in the shape (a fit's objective has no jumps).
//
// A region's weight for a feature is the product of
// - its candidacy: 0 for an area below 0.04 R², 1 above 0.06 R², a smoothstep between (the
//   published rule's cut at 0.05 R² is where it is one half), and 0 when it touches the proximal edge;
// - its share of the feature's side: 1 inside the side farther than 10° from its ends, a smoothstep
//   across them, so that a region centred on a side's end counts half to each of the two sides:
//   lateral epicondyle (0°, 180°), medial (−180°, 0°), anterior concavity (−90°, 90°), posterior
//   concavity the rest (it crosses the seam θ = ±π);
// and the choice of the largest is a soft maximum: with q_r = candidacy × share and
// e_r = exp((q_r A_r − max_k q_k A_k)/τ), τ = 0.01 R², the feature's area and volume are
// Σ_r w_r (A_r, V_r) with w_r = q_r e_r / max(1, Σ_k q_k e_k). One region clear of the ramps, far
// larger than the others on its side, gives exactly its own area and volume (the published rule);
// a region shrinking below the cut or crossing a side's end fades out continuously. Only a merge
// of two regions of comparable area (a saddle of h crossing the level) still changes the largest
// region at once: a region-based metric cannot avoid that.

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
    bool found = false;            // some region has weight for it; absent: area and volume 0
    double area = 0, volume = 0;   // the weighted metrics [R²], [R³]
    double presence = 0;           // Σ_r w_r ∈ [0, 1]: 1 for a clear feature
    MapRegion region;              // the region of largest weight (its own area, volume and centroid)
  };

  // A region of the map and what step 9 made of it.
  struct RegionChoice
  {
    MapRegion region;
    double candidacy = 0;          // the area's smoothstep, 0 when touching the proximal edge
    bool candidate = false;        // candidacy > 0
    std::string chosen_as;         // the feature it weighs most in; empty when none
  };

  struct EpicondyleMetrics
  {
    std::vector<Feature> features; // in the order of `name`s above
    std::vector<RegionChoice> regions; // every region found: +0.2 then −0.2, each by decreasing area
    const Feature &feature(const std::string &name) const;
  };

  constexpr double minimum_candidate_area = 0.05; // [R²], step 9: candidacy one half
  constexpr double candidate_area_ramp = 0.01;    // [R²]: candidacy 0 at the cut − this, 1 at the cut + this
  constexpr double side_ramp_deg = 10;            // half-width of the smoothstep across a side's ends
  constexpr double largest_temperature = 0.01;    // τ of the soft maximum [R²]

  // The candidacy of a region of area A [R²] (not touching the proximal edge).
  double candidacy(double area);
  // The share of a region centred at azimuth θ [deg] in the side centred at `centre` [deg] that
  // spans ±90° about it; the opposite side's share is 1 minus this.
  double side_share(double azimuth_deg, double centre_deg);

  EpicondyleMetrics epicondyle_metrics(const SurfaceMap &map, double level = 0.2);

  // The four metrics the growth fit compares with the measured limbs, in this order: lateral and
  // medial epicondyle, area [R²] and volume [R³] of each.
  constexpr std::size_t n_fitted_metrics = 4;
  using MetricValues = std::array<double, n_fitted_metrics>;
  extern const std::array<std::string, n_fitted_metrics> fitted_metrics;
  // Their values on a map's metrics (a feature not found counts as area and volume 0).
  MetricValues fitted_metric_values(const EpicondyleMetrics &m);
} // namespace jointcal
