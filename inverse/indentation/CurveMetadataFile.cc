// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/CurveMetadataFile.h"

#include "forward/ParameterFile.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace jointcal
{
  void read_curve_metadata(const std::string &file, std::vector<IndentationCurve> &curves, const bool every_curve_read)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file + ": cannot open the metadata file");
    nlohmann::json j;
    try
      {
        in >> j;
      }
    catch (const nlohmann::json::exception &e)
      {
        throw InputError(file + ": not valid JSON (" + std::string(e.what()) + ")");
      }
    auto apply = [&](const nlohmann::json &entry, CurveMetadata &m, const std::string &context) {
      for (const auto &[key, value] : entry.items())
        {
          if (key == "curves")
            continue;
          if (!value.is_number())
            throw InputError(file + ": " + context + "'" + key + "' must be a number");
          const double v = value.get<double>();
          if (key == "indenter_radius_um" && v > 0)
            m.indenter_radius_um = v;
          else if (key == "sample_thickness_um" && v > 0)
            m.sample_thickness_um = v;
          else if (key == "contact_point_um")
            m.contact_point_um = v;
          else if (key == "baseline_force_uN" && std::isfinite(1e3 * v))
            m.baseline_force_nN = 1e3 * v;
          else if (key == "baseline_force_uN") // finite in uN, beyond a double in nN
            throw InputError(file + ": " + context + "'" + key + "' = " + value.dump() + " is out of range");
          else if (key == "indenter_radius_um" || key == "sample_thickness_um")
            throw InputError(file + ": " + context + "'" + key + "' = " + value.dump() + " must be positive");
          else
            throw InputError(file + ": " + context + "unknown key '" + key +
                             "' (known: indenter_radius_um, sample_thickness_um, contact_point_um, baseline_force_uN)");
        }
    };
    for (auto &c : curves)
      apply(j, c.metadata, "");
    if (j.contains("curves"))
      for (const auto &[name, entry] : j["curves"].items())
        {
          bool found = false;
          for (auto &c : curves)
            if (c.name == name)
              {
                apply(entry, c.metadata, "curve '" + name + "': ");
                found = true;
              }
          if (!found && every_curve_read)
            throw InputError(file + ": curve '" + name + "' is not in the data");
        }
  }
} // namespace jointcal
