#pragma once
// `jointcal morphometrics SURFACE`: the 2-D surface map and the epicondyle metrics of a surface
// (MORPHOMETRICS.md), with the map in HDF5, a figure and a JSON summary.

#include <CLI/CLI.hpp>

namespace jointcal
{
  void add_morphometrics_command(CLI::App &app, int &status);
} // namespace jointcal
