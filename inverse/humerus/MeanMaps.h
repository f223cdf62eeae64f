// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The measured group-mean surface maps (data/maps/heatmap_means.h5: DMSO_HeatmapMean and
// GSK_HeatmapMean, 209 × 152) and the misfit of predicted maps to them: the RMS of predicted −
// measured over the bins both have, optionally only distal of a height Y (docs/morphometrics.md step 6:
// Y = 3 R is the cap base).

#include <utility>
#include <string>
#include <vector>

namespace jointcal
{
  struct MeanMaps
  {
    std::string file;
    std::vector<double> control, gsk101; // h[i * 152 + j] as SurfaceMap::h; NaN = empty bin
    bool empty() const { return control.empty(); }
  };

  // InputError naming the file when it is not of that layout.
  MeanMaps read_mean_maps(const std::string &file);

  // The RMS misfits [R] a fit compares: each group's map, and the treatment effect's (control −
  // GSK101) map; NaN where no bin has both.
  struct MapMisfit
  {
    double control, gsk101, effect;
  };
  MapMisfit map_misfit(const MeanMaps &measured, const std::vector<double> &control, const std::vector<double> &gsk101,
                       double from_height = 0);
  // The centroid azimuth [deg, map frame] of each feature of a map h[i * 152 + j] (EpicondyleMetrics.h:
  // lateral and medial epicondyle, anterior and posterior concavity), NaN where it is not found.
  std::vector<std::pair<std::string, double>> centroid_azimuths(const std::vector<double> &h);

  // RMS of a − b over the bins both have at heights Y >= from_height [R].
  double map_rms(const std::vector<double> &a, const std::vector<double> &b, double from_height = 0);
} // namespace jointcal
