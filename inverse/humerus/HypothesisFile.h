#pragma once
// A list of growth hypotheses for `jointcal compare`, one per line, in three columns separated by
// blanks:
//   NAME  CONFIGURATION  FREE
// NAME: letters, digits, '-', '_'; CONFIGURATION: a .prm file set on top of the base configuration
// (a path relative to the list's folder), or '-' for the base alone; FREE: the free parameters,
// comma-separated, as `fit-growth --free` takes them (k_b,k_m first). '#' starts a comment.

#include <string>
#include <vector>

namespace jointcal
{
  struct Hypothesis
  {
    std::string name;
    std::string configuration;     // the resolved path; empty for the base alone
    std::vector<std::string> free; // k_b, k_m, then alpha and load parameters
  };

  // InputError "FILE:LINE: what is wrong" for a malformed line, a name given twice, a missing
  // configuration file, or an empty list.
  std::vector<Hypothesis> read_hypotheses(const std::string &file);
} // namespace jointcal
