// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/statistics/MorphometricsTable.h"

#include "forward/ParameterFile.h"
#include "forward/io/CsvCells.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

namespace jointcal
{
  std::vector<std::string> MorphometricsTable::groups() const
  {
    std::vector<std::string> g;
    for (const auto &r : rows)
      if (std::find(g.begin(), g.end(), r.group) == g.end())
        g.push_back(r.group);
    return g;
  }

  MorphometricsTable MorphometricsTable::per_animal() const
  {
    MorphometricsTable t{metrics, {}};
    std::map<std::pair<std::string, std::string>, std::size_t> index; // (group, animal) → row
    std::vector<unsigned int> limbs;
    for (const auto &r : rows)
      {
        const auto key = std::make_pair(r.group, r.animal);
        auto found = index.find(key);
        if (found == index.end())
          {
            index[key] = t.rows.size();
            t.rows.push_back({r.group, r.animal, "mean", r.values});
            limbs.push_back(1);
            continue;
          }
        auto &v = t.rows[found->second].values;
        for (std::size_t k = 0; k < v.size(); ++k)
          v[k] += r.values[k];
        ++limbs[found->second];
      }
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      for (auto &v : t.rows[i].values)
        v /= limbs[i];
    return t;
  }

  MorphometricsTable read_morphometrics_csv(const std::string &file)
  {
    std::ifstream in;
    std::string text;
    std::size_t line_no = 0;
    const std::vector<std::string> header = open_csv(in, file, text, line_no);
    const std::size_t header_line = line_no;
    auto column = [&](const std::string &name) {
      const auto found = std::find(header.begin(), header.end(), name);
      if (found == header.end())
        throw InputError(csv_where(file, header_line) + "missing column '" + name + "'");
      return std::size_t(found - header.begin());
    };
    const std::size_t group = column("group"), animal = column("animal"), side = column("side");

    // A column is a metric when any of its cells is a number; then every cell of it must be one.
    std::vector<std::vector<std::string>> cells;
    std::vector<std::size_t> lines;
    while (next_csv_line(in, text, line_no))
      {
        cells.push_back(csv_row(text, header.size(), csv_where(file, line_no)));
        lines.push_back(line_no);
      }
    MorphometricsTable t;
    std::vector<std::size_t> metric_columns;
    for (std::size_t c = 0; c < header.size(); ++c)
      if (c != group && c != animal && c != side)
        for (const auto &row : cells)
          if (!row[c].empty() && row[c].find_first_not_of("0123456789+-.eE") == std::string::npos)
            {
              metric_columns.push_back(c);
              t.metrics.push_back(header[c]);
              break;
            }
    for (std::size_t r = 0; r < cells.size(); ++r)
      {
        const std::string at = csv_where(file, lines[r]);
        MorphometricsTable::Row row{cells[r][group], cells[r][animal], cells[r][side], {}};
        if (row.group.empty() || row.animal.empty())
          throw InputError(at + "empty group or animal");
        for (const std::size_t c : metric_columns)
          {
            // The statistics square and sum the values: beyond 1e100 they would overflow to inf.
            const double v = csv_number(cells[r][c], header[c], at);
            if (std::abs(v) > 1e100)
              throw InputError(at + "column '" + header[c] + "': '" + cells[r][c] + "' is out of range (|value| > 1e100)");
            row.values.push_back(v);
          }
        t.rows.push_back(std::move(row));
      }
    if (t.rows.empty())
      throw InputError(csv_where(file, header_line) + "no data rows after the header");
    if (t.metrics.empty())
      throw InputError(csv_where(file, header_line + 1) + "no numeric metric column");
    return t;
  }
} // namespace jointcal
