#pragma once
// `jointcal morphometrics SURFACE`: the 2-D surface map and the epicondyle metrics of a surface
// (MORPHOMETRICS.md), with the map in HDF5, a figure and a JSON summary.

#include "forward/morphometrics/SurfaceMap.h"

#include <CLI/CLI.hpp>

#include <string>

namespace jointcal
{
  struct MorphometricsSettings
  {
    std::string surface, dataset, frame = "aligned", output = "morphometrics.h5", summary,
                                  figure = "morphometrics.png";
    double displacement_scale = 0;
    SurfaceMapOptions map;
  };

  int run_morphometrics(const MorphometricsSettings &s);
  void add_morphometrics_command(CLI::App &app, int &status);
} // namespace jointcal
