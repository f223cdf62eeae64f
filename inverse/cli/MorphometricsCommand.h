#pragma once
// `jointcal morphometrics SURFACE`: the 2-D surface map and the epicondyle metrics of a surface
// (MORPHOMETRICS.md), or the metrics of an existing map (`--map`), with the map in HDF5, a figure
// and a JSON summary.

#include "forward/morphometrics/SurfaceMap.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <optional>
#include <string>

namespace jointcal
{
  struct MorphometricsSettings
  {
    std::string surface, dataset, map_dataset, frame = "aligned", output = "morphometrics.h5", summary,
                                               figure = "morphometrics.png";
    double displacement_scale = 0;
    std::optional<double> trim_fraction; // unset: the frame's (0.02; 0 in the given frame, whose map begins at Y = 0)
    SurfaceMapOptions map;
  };

  int run_morphometrics(const MorphometricsSettings &s);
  void add_morphometrics_command(CLI::App &app, int &status);
} // namespace jointcal
