#pragma once
// The material, growth and solver parameters of a humerus run: from a parameter file, or the
// embedded defaults (the paper's parameters, pressure-driven growth, fixed steps, factorisation reuse).

#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/SolverParameters.h"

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
} // namespace jointcal
