// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// docs/morphometrics.md steps 8 and 10: the regions of a surface map above +0.2 (epicondyles) or below
// −0.2 (concavities), with their area and volume in map units (R², R³).
//
// The map is interpolated linearly on triangles (each square of four neighbouring bins split
// along its diagonal), periodically in azimuth, and as one field over shaft and cap (the cap base
// Y = H is an ordinary row). A region is a connected part of {h > 0.2} (or {h < −0.2}) of that
// interpolant, its area the area enclosed by its contour, its volume ∫∫ (h − level) dA over it.
// Squares with an empty bin are outside every region.

#include <vector>

namespace jointcal
{
  struct MapRegion
  {
    double level = 0;              // +0.2 or −0.2
    double area = 0, volume = 0;   // [R²], [R³] (volume < 0 for concavities)
    double centroid_azimuth_deg = 0, centroid_height = 0;
    // Step 9: the region reaches where the map's data begin proximally: row 0, or a bin whose
    // neighbour below is empty (the mean surfaces have no row 0; a tilted cut starts at other rows).
    bool touches_proximal_edge = false;
  };

  // Regions of a map h[i * 152 + j], values at (SurfaceMap::azimuth(i), SurfaceMap::height(j)).
  std::vector<MapRegion> map_regions(const std::vector<double> &h, double level);
} // namespace jointcal
