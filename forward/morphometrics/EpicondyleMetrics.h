#pragma once
// MORPHOMETRICS.md steps 8–10: the regions of a surface map above +0.2 (epicondyles) and below
// −0.2 (concavities), selected by side, with their area and volume in map units (R², R³).
//
// The map is interpolated linearly on triangles (each square of four neighbouring bins split
// along its diagonal), periodically in azimuth: a region is a connected part of {h > 0.2} (or
// {h < −0.2}) of that interpolant, its area the area enclosed by its contour, and its volume
// ∫∫ (h − level) dA over it. Squares with an empty bin are outside every region.

#include "forward/morphometrics/SurfaceMap.h"

#include <string>
#include <vector>

namespace jointcal
{
  struct MapRegion
  {
    double level = 0;              // +0.2 or −0.2
    double area = 0, volume = 0;   // [R²], [R³] (volume < 0 for concavities)
    double centroid_azimuth_deg = 0, centroid_height = 0;
  };

  struct Feature
  {
    std::string name;              // lateral_epicondyle, medial_epicondyle, anterior_concavity, posterior_concavity
    bool found = false;            // absent: area and volume 0
    MapRegion region;
  };

  struct EpicondyleMetrics
  {
    std::vector<Feature> features; // in the order of `name`s above
    std::vector<MapRegion> regions; // every region found, both levels
    const Feature &feature(const std::string &name) const;
  };

  // Regions of a map, values at (SurfaceMap::azimuth(i), SurfaceMap::height(j)).
  std::vector<MapRegion> map_regions(const std::vector<double> &h, double level);
  EpicondyleMetrics epicondyle_metrics(const SurfaceMap &map, double level = 0.2);
} // namespace jointcal
