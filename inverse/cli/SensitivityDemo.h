#pragma once
// The sensitivity part of `jointcal demo`: Sobol' indices of the closed-form indentation over its
// default ranges, and the local elasticities with the Fisher information of the humerus growth at
// level (a) on the idealised humerus; each with its result, summary and HTML report.

#include <string>
#include <vector>

namespace jointcal
{
  // results (out): the result files written, for the demo's index.
  int run_sensitivity_demo(const std::string &directory, std::vector<std::string> &results);
} // namespace jointcal
