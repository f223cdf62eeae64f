#pragma once
// Reading indentation curves from CSV (data/README.md): a header row of columns time_<unit>,
// depth_<unit>, force_<unit> and an optional `curve` column; lines starting with '#' are comments.
// Values are converted to s, µm and nN. Metadata come from an optional JSON sidecar FILE.json.

#include "inverse/indentation/IndentationCurve.h"

#include <string>
#include <vector>

namespace jointcal
{
  // Every curve of the file, in order of first appearance. Throws InputError "FILE:LINE: ...".
  std::vector<IndentationCurve> read_indentation_csv(const std::string &file, const CurveMetadata &defaults = {});

  // Overrides the metadata from FILE (JSON): top-level keys apply to every curve, entries of
  // "curves": {"NAME": {...}} to one. Keys: indenter_radius_um, sample_thickness_um,
  // contact_point_um, baseline_force_uN. Throws InputError naming the file and key.
  void read_curve_metadata(const std::string &file, std::vector<IndentationCurve> &curves);
} // namespace jointcal
