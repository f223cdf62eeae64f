#pragma once
// The material, growth and solver parameters of a humerus run: from a parameter file, or the
// embedded defaults (the paper's parameters, pressure-driven growth, fixed steps, factorisation reuse).

#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/SolverParameters.h"

#include <nlohmann/json.hpp>

#include <string>

namespace jointcal
{
  struct HumerusConfiguration
  {
    MaterialParameters material;
    GrowthParameters growth;
    SolverParameters solver;
  };

  HumerusConfiguration read_humerus_configuration(const std::string &config); // empty: the embedded defaults

  // Every value of the configuration that changes a result, for a journal's identity.
  nlohmann::json identity(const HumerusConfiguration &c);
} // namespace jointcal
