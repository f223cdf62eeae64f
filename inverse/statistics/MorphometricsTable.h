// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The per-limb morphometrics table (data/morphometrics/humeri_morphometrics.csv layout):
// columns group, animal, side, then numeric metric columns; other text columns (mat_key) are
// carried along unread. Animal ids are unique within a group only.

#include <string>
#include <vector>

namespace jointcal
{
  struct MorphometricsTable
  {
    std::vector<std::string> metrics;      // names of the numeric columns, in file order
    struct Row
    {
      std::string group, animal, side;
      std::vector<double> values;          // one per metric
    };
    std::vector<Row> rows;
    std::vector<std::string> groups() const; // in order of first appearance
    // Left and right limbs of each animal averaged: one row per (group, animal), side "mean".
    MorphometricsTable per_animal() const;
  };

  // Throws InputError "FILE:LINE: what is wrong" for malformed input.
  MorphometricsTable read_morphometrics_csv(const std::string &file);
} // namespace jointcal
