// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// One description of a result drives both of its files: the result is a JSON tree, written as the
// JSON summary and, by a fixed mapping, as the HDF5 result (data/README.md):
//   object → group;  number, string, bool → attribute (integers as int64, bools as 0/1);
//   array of numbers → 1-D float64 dataset;  array of equal-length arrays of numbers → 2-D dataset;
//   array of strings → 1-D UTF-8 string dataset;  null (a non-finite number) → a NaN attribute.
// The HDF5 file is written to a temporary name and renamed into place: it is complete or absent.

#include <nlohmann/json.hpp>

#include <string>

namespace jointcal
{
  // Throws InputError "FILE: cannot write the result" when the file cannot be made.
  void write_result_tree(const std::string &file, const nlohmann::json &tree);
} // namespace jointcal
