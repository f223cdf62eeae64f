#pragma once
// `jointcal forward indentation`: one ramp-hold indentation curve at given parameters, sampled
// with instrument-like noise and written as CSV (the generator of the bundled data).

#include "forward/MaterialParameters.h"
#include "forward/indentation/IndentationModel.h"
#include "inverse/indentation/SyntheticCurve.h"

#include <CLI/CLI.hpp>

#include <string>

namespace jointcal
{
  struct ForwardIndentationSettings
  {
    std::string model = "closed-form", csv, name = "A";
    MaterialParameters material;
    Sampling sampling;
    double radius = 25;
    IndentationFeOptions fe;
  };

  int run_forward_indentation(const ForwardIndentationSettings &s, const std::string &command_line);
  void add_forward_indentation_command(CLI::App &forward, int &status);
} // namespace jointcal
