// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Reading indentation curves from text (data/README.md), converted to s, µm and nN:
// - the project CSV: a header row time_<unit>, depth_<unit>, force_<unit> and an optional `curve`
//   column holding several curves;
// - any delimited text (tab, semicolon or comma, detected from the header) whose header names the
//   quantities with their units as `name_unit`, `name (unit)` or `name [unit]`, after any preamble
//   lines; blank lines and '#' comments are skipped, other columns ignored, and a semicolon- or
//   tab-separated file may use decimal commas;
// - the TriboScan (Hysitron/Bruker) text export, recognised by its `Number of Points = N` preamble
//   line: its row count is checked against N.
// Depths before contact may be negative (the approach).

#include "inverse/indentation/IndentationCurve.h"

#include <string>
#include <vector>

namespace jointcal
{
  // Every curve of the file, in order of first appearance. Throws InputError "FILE:LINE: ...".
  std::vector<IndentationCurve> read_indentation_curves(const std::string &file, const CurveMetadata &defaults = {});
} // namespace jointcal
