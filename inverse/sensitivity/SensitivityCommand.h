#pragma once
// `jointcal sensitivity SCENE`: local elasticities with the Fisher information, one-at-a-time
// sweeps, Morris screening or Sobol' indices of a scene's observables over parameter ranges.

#include <CLI/CLI.hpp>

#include <string>

namespace jointcal
{
  // command_line: the program's real argv, recorded in the result.
  void add_sensitivity_command(CLI::App &app, int &status, const std::string &command_line);
} // namespace jointcal
