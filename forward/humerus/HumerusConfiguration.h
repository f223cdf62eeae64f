// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The material, growth and solver parameters of a humerus run: the embedded defaults, and a
// parameter file on top of them.

#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/SolverParameters.h"
#include "forward/humerus/HumerusLoading.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace jointcal
{
  struct HumerusConfiguration
  {
    MaterialParameters material;
    GrowthParameters growth;
    SolverParameters solver;
    HumerusLoading loading; // the commands put it into the scene (whose identity carries it)
  };

  // The humerus commands' defaults: the paper's parameters, pressure-driven growth, fixed steps and
  // factorisation reuse.
  HumerusConfiguration humerus_defaults();
  // The defaults with what the parameter file CONFIG sets on top (empty: the defaults alone).
  HumerusConfiguration read_humerus_configuration(const std::string &config);
  // The defaults with each file's settings on top of the previous ones (a hypothesis's file on the
  // base configuration: it need set only what differs).
  HumerusConfiguration read_humerus_configuration(const std::vector<std::string> &configs);

  // Every value of the configuration that changes a result, for a journal's identity, but the
  // loading, which the scene's identity holds.
  nlohmann::json identity(const HumerusConfiguration &c);
} // namespace jointcal
