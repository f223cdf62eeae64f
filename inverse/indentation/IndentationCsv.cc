#include "inverse/indentation/IndentationCsv.h"

#include "inverse/CsvCells.h"

#include "forward/ParameterFile.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace jointcal
{
  namespace
  {
    // A measured quantity's column: its position and the factor to internal units.
    struct Column
    {
      int index = -1;
      double factor = 1;
    };

    struct Quantity
    {
      const char *name;
      std::map<std::string, double> units; // suffix → factor to the internal unit
      const char *known;
    };

    const Quantity quantities[] = {
      {"time", {{"s", 1.0}, {"ms", 1e-3}}, "s, ms"},
      {"depth", {{"um", 1.0}, {"nm", 1e-3}, {"mm", 1e3}, {"m", 1e6}}, "um, nm, mm, m"},
      {"force", {{"nN", 1.0}, {"uN", 1e3}, {"mN", 1e6}, {"N", 1e9}}, "nN, uN, mN, N"},
    };

  } // namespace

  std::vector<IndentationCurve> read_indentation_csv(const std::string &file, const CurveMetadata &defaults)
  {
    std::ifstream in;
    std::string text;
    std::size_t line_no = 0;
    const std::vector<std::string> header = open_csv(in, file, text, line_no);
    const std::size_t header_line = line_no;
    for (const auto &h : header)
      if (h.find_first_not_of("0123456789.+-eE ") == std::string::npos)
        throw InputError(csv_where(file, header_line) + "missing header row (first row is '" + csv_trim(text) + "')");

    Column columns[3];
    int curve_column = -1;
    for (std::size_t c = 0; c < header.size(); ++c)
      {
        const std::string &h = header[c];
        if (h == "curve")
          {
            curve_column = int(c);
            continue;
          }
        const auto underscore = h.rfind('_');
        const std::string stem = h.substr(0, underscore), unit = underscore == std::string::npos ? "" : h.substr(underscore + 1);
        for (unsigned int q = 0; q < 3; ++q)
          if ((underscore == std::string::npos ? h : stem) == quantities[q].name)
            {
              if (unit.empty())
                throw InputError(csv_where(file, header_line) + "column '" + h + "' has no unit suffix (e.g. " +
                                 quantities[q].name + "_" + quantities[q].units.begin()->first + ")");
              const auto u = quantities[q].units.find(unit);
              if (u == quantities[q].units.end())
                throw InputError(csv_where(file, header_line) + "unknown unit '" + unit + "' in column '" + h +
                                 "' (known: " + quantities[q].known + ")");
              if (columns[q].index >= 0)
                throw InputError(csv_where(file, header_line) + "two " + quantities[q].name + " columns");
              columns[q] = {int(c), u->second};
            }
      }
    for (unsigned int q = 0; q < 3; ++q)
      if (columns[q].index < 0)
        throw InputError(csv_where(file, header_line) + "missing column '" + quantities[q].name + "_<unit>'");

    std::vector<IndentationCurve> curves;
    std::map<std::string, std::size_t> by_name;
    while (next_csv_line(in, text, line_no))
      {
        const std::string at = csv_where(file, line_no);
        const std::vector<std::string> cells = csv_row(text, header.size(), at);
        const std::string name = curve_column >= 0 ? cells[curve_column] : file;
        if (name.empty())
          throw InputError(at + "empty curve name");
        auto found = by_name.find(name);
        if (found == by_name.end())
          {
            found = by_name.emplace(name, curves.size()).first;
            curves.emplace_back();
            curves.back().name = name;
            curves.back().source = file;
            curves.back().metadata = defaults;
          }
        IndentationCurve &curve = curves[found->second];
        double v[3];
        for (unsigned int q = 0; q < 3; ++q)
          v[q] = columns[q].factor * csv_number(cells[columns[q].index], header[columns[q].index], at);
        if (!curve.time_s.empty() && !(v[0] > curve.time_s.back()))
          throw InputError(at + "time " + cells[columns[0].index] + " does not increase in curve '" + name + "'");
        if (v[1] < 0)
          throw InputError(at + "negative depth " + cells[columns[1].index] + " in column '" + header[columns[1].index] + "'");
        curve.time_s.push_back(v[0]);
        curve.depth_um.push_back(v[1]);
        curve.force_nN.push_back(v[2]);
        curve.line.push_back(line_no);
      }
    if (curves.empty())
      throw InputError(csv_where(file, line_no) + "no data rows after the header");
    return curves;
  }

  void read_curve_metadata(const std::string &file, std::vector<IndentationCurve> &curves)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file + ": cannot open the metadata file");
    nlohmann::json j;
    try
      {
        in >> j;
      }
    catch (const nlohmann::json::parse_error &e)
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
          else if (key == "baseline_force_uN")
            m.baseline_force_nN = 1e3 * v;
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
          if (!found)
            throw InputError(file + ": curve '" + name + "' is not in the data");
        }
  }
} // namespace jointcal
