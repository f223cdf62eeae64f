#pragma once
// `jointcal forward humerus`: one flexion–extension cycle of the humerus (MODEL.md scene 1) on the
// real mesh or the idealised one, with its HDF5 result, VTU and published-layout surface VTK.

#include <CLI/CLI.hpp>

namespace jointcal
{
  void add_forward_humerus_command(CLI::App &forward, int &status);
} // namespace jointcal
