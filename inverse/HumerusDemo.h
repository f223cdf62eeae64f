#pragma once
// The humerus part of `jointcal demo`: one growth cycle of the embedded idealised humerus, its
// surface, and the shape metrics of the reference surface, with their figure.

#include <string>

namespace jointcal
{
  int run_humerus_demo(const std::string &directory);
} // namespace jointcal
