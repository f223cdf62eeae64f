// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Per-curve metadata from a JSON sidecar (data/README.md): top-level keys apply to every curve,
// entries of "curves": {"NAME": {...}} to one. Keys: indenter_radius_um, sample_thickness_um,
// contact_point_um, baseline_force_uN.

#include "inverse/indentation/IndentationCurve.h"

#include <string>
#include <vector>

namespace jointcal
{
  // Overrides the curves' metadata from FILE; throws InputError naming the file and key, and, when
  // every_curve_read, for an entry of "curves" that names no curve of the data (false: some file
  // could not be read, and the entry may be one of its curves).
  void read_curve_metadata(const std::string &file, std::vector<IndentationCurve> &curves, bool every_curve_read = true);
} // namespace jointcal
