// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Reading indentation curves from text (data/README.md), converted to s, µm and nN:
// - the project CSV: a header row time_<unit>, depth_<unit>, force_<unit> and an optional `curve`
//   column holding several curves;
// - any delimited text (tab, semicolon or comma, detected from the header) whose header names the
//   quantities (CurveColumns.h) with their units in the same cells or in a units row under the
//   names, after any preamble lines; cells may be quoted; blank lines and '#' comments are
//   skipped, other columns ignored, and a semicolon- or tab-separated file may use decimal commas;
// - a preamble that declares the number of rows (`Number of Points = N`, the TriboScan export's
//   line, or `Points: N`, `Number of samples, N`, ...): the row count is checked against N.
// Where several columns name one quantity (two load channels, a step time beside the elapsed
// time), the one the data single out is used (the only time that increases, the only depth or force
// that varies) with a note, or the one chosen by name. Depths before contact may be negative (the
// approach); the signs of compression are settled by prepare_curve().

#include "inverse/indentation/IndentationCurve.h"

#include <array>
#include <string>
#include <vector>

namespace jointcal
{
  // Every curve of the file, in order of first appearance; columns: the time, depth and force
  // columns chosen by name (empty: found from the header and the data). Throws InputError
  // "FILE:LINE: ...".
  std::vector<IndentationCurve> read_indentation_curves(const std::string &file, const CurveMetadata &defaults = {},
                                                        const std::array<std::string, 3> &columns = {});
} // namespace jointcal
