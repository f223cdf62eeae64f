// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal morphometrics SURFACE`: the 2-D surface map and the epicondyle metrics of a surface
// (docs/morphometrics.md), or the metrics of an existing map (`--map`), with the map in HDF5, a figure
// and a JSON summary.

#include "forward/Words.h"
#include "forward/morphometrics/SurfaceMap.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <optional>
#include <string>

namespace jointcal
{
  // The frame a surface is given in (docs/morphometrics.md, Frame).
  enum class SurfaceFrame
  {
    aligned, // z distal up, lateral +y
    fe,      // the paper's FE frame: turned 180° about z first
    given    // already the map's frame: no cylinder refit, no trim
  };
  inline const Words<SurfaceFrame> &surface_frames()
  {
    static const Words<SurfaceFrame> words{{"aligned", SurfaceFrame::aligned}, {"fe", SurfaceFrame::fe},
                                           {"given", SurfaceFrame::given}};
    return words;
  }

  struct MorphometricsSettings
  {
    std::string surface, dataset, map_dataset, output = "morphometrics.h5", summary, figure = "morphometrics.png";
    SurfaceFrame frame = SurfaceFrame::aligned;
    double displacement_scale = 0;
    std::optional<double> trim_fraction; // unset: the frame's (0.02; 0 in the given frame, whose map begins at Y = 0)
    SurfaceMapOptions map;
  };

  int run_morphometrics(const MorphometricsSettings &s);
  void add_morphometrics_command(CLI::App &app, int &status);
} // namespace jointcal
