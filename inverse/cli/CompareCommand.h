#pragma once
// `jointcal compare`: fits each growth hypothesis of a list (inverse/humerus/HypothesisFile.h) on
// the same targets and maps, each journaled and written as its own fit-growth result, and ranks
// them (inverse/humerus/HypothesisComparison.h): the printout, the HDF5 result and the JSON
// summary carry the same table.

#include <CLI/CLI.hpp>

namespace jointcal
{
  void add_compare_command(CLI::App &app, int &status);
} // namespace jointcal
