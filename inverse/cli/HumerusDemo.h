#pragma once
// The humerus part of `jointcal demo`: the growth fit (level a) on the embedded idealised humerus
// against the embedded group means, with its report, χ² map, profiles and predicted maps.

#include <string>

namespace jointcal
{
  int run_humerus_demo(const std::string &directory);
} // namespace jointcal
