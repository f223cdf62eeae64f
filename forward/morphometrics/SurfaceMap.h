// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// docs/morphometrics.md steps 2–7: a humerus surface (points in the aligned frame: z proximo-distal with
// the distal end at max z, lateral at +y) → trimmed, cylinder-fitted, capped by a hemisphere →
// the signed normalised distance h unwrapped onto the 2-D surface map.
//
// Map convention (that of data/maps/heatmap_means.h5): square bins of width
// s = 2π/209; column i sits at azimuth θ_i = −π + (i + 1)s (i = 0 … 208, periodic), row j at the
// proximo-distal coordinate Y_j = j s (j = 0 … 151; Y ≤ 3 on the shaft, 3 + elevation on the cap).
// A point goes to the bin whose coordinates are nearest (bins centred on them).

#include "forward/Words.h"

#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace jointcal
{
  // The reference "bullet": the shaft cylinder (axis along z through (axis_x, axis_y), radius) capped
  // by the hemisphere centred on the axis at cap_centre_z; in the input's units.
  struct BulletFrame
  {
    double radius = 0, axis_x = 0, axis_y = 0, cap_centre_z = 0;
  };

  // The frame of the map itself, in which Y = z on the shaft: axis z through the origin, radius 1,
  // the cap centred at z = H. The mean surfaces of data/maps/mean_surfaces.h5 were built
  // in it from the published maps; step 4 would put their cap centre elsewhere (z = 2.970 and
  // 2.985: h at the pole is not 0), so a given frame takes the cap centre from H, not from step 4.
  inline BulletFrame map_frame(double shaft_height) { return {1.0, 0.0, 0.0, shaft_height}; }

  // The loss of the cylinder fit (step 3): least squares, or Huber's with scale 0.05 R.
  enum class CylinderLoss
  {
    none,
    huber
  };
  inline const Words<CylinderLoss> &cylinder_losses()
  {
    static const Words<CylinderLoss> words{{"none", CylinderLoss::none}, {"huber", CylinderLoss::huber}};
    return words;
  }

  struct SurfaceMapOptions
  {
    double trim_fraction = 0.02;  // of the z-extent, cut at the proximal end (FE 0.02, segmented 0.2)
    double shaft_height = 3.0;    // H, radii of shaft under the cap
    CylinderLoss cylinder_loss = CylinderLoss::none;
    bool tilt_diagnostic = true;  // also fit a free-axis cylinder and report its tilt (a check, not used)
    BulletFrame frame;            // radius > 0: use this frame instead of fitting steps 3–4
  };

  struct SurfaceMap
  {
    static constexpr unsigned int n_azimuth = 209, n_height = 152;
    static double bin_width() { return 2 * M_PI / n_azimuth; }
    static double azimuth(unsigned int i) { return -M_PI + (i + 1) * bin_width(); }
    static double height(unsigned int j) { return j * bin_width(); }
    std::vector<double> h;        // [i * n_height + j], NaN = empty bin
    double at(unsigned int i, unsigned int j) const { return h[i * n_height + j]; }

    BulletFrame frame;            // fitted (or given)
    double tilt_deg = 0;          // of a free-axis cylinder fit (a diagnostic; 0 with a given frame)
    unsigned int points_used = 0;
  };

  // Steps 1–4 on a point cloud: duplicates removed, the proximal end trimmed, the bullet fitted
  // (or the given frame taken). The frame is continuous in the points: the cylinder's shaft points
  // and the cap top are chosen by smooth weights, not by hard cuts (SurfaceMap.cc).
  struct PreparedSurface
  {
    std::vector<dealii::Point<3>> points; // without duplicates and trimmed
    BulletFrame frame;
    double tilt_deg = 0;
    double trim_z = 0;                    // points below were cut (step 2)
  };
  PreparedSurface prepare_surface(std::vector<dealii::Point<3>> points, const SurfaceMapOptions &options);

  // Steps 5–6 for one point: its map coordinates (azimuth X ∈ (−π, π], height Y) and h.
  struct MapPoint
  {
    double X = 0, Y = 0, h = 0;
  };
  MapPoint map_point(const dealii::Point<3> &x, const BulletFrame &frame, double shaft_height);

  // Steps 1–7 on a point cloud: the mean h of the points in each bin (InterpolatedMap.h maps a
  // surface with connectivity by interpolation instead).
  SurfaceMap surface_map(std::vector<dealii::Point<3>> points, const SurfaceMapOptions &options);
  // Step 7: fills every empty bin of h[i * 152 + j] that has data on both sides in azimuth
  // (periodic) or along the proximo-distal direction, by linear interpolation between them.
  void fill_empty_bins(std::vector<double> &h);
} // namespace jointcal
