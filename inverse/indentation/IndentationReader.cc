// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/IndentationReader.h"

#include "forward/ParameterFile.h"
#include "forward/io/CsvCells.h"
#include "inverse/indentation/CurveColumns.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>

namespace jointcal
{
  namespace
  {
    // A header row: its line, delimiter, cells and the columns of the three quantities.
    struct Header
    {
      std::size_t line = 0;
      char delimiter = ',';
      std::vector<std::string> cells;
      int column[3] = {-1, -1, -1};
      double factor[3] = {1, 1, 1};
      int curve_column = -1;
    };

    bool is_number(const std::string &cell)
    {
      double v;
      return !cell.empty() && parse_number(cell, v);
    }

    // The delimiter under which a line names the most quantities (tab, then semicolon, then comma on ties).
    std::pair<char, unsigned int> header_delimiter(const std::string &line)
    {
      std::pair<char, unsigned int> best{',', 0};
      for (const char d : {'\t', ';', ','})
        {
          unsigned int named = 0;
          for (const auto &cell : split_cells(line, d))
            named += names_curve_quantity(cell);
          if (named > best.second)
            best = {d, named};
        }
      return best;
    }

    // The N of a TriboScan preamble line `Number of Points = N`, if the line is one. Read by hand:
    // std::regex recurses once per character and overflows the stack on a long line.
    std::optional<std::string> declared_count(const std::string &t)
    {
      const char *blanks = " \t\n\v\f\r";
      const std::string key = "Number of Points";
      std::size_t i = t.find_first_not_of(blanks);
      if (i == std::string::npos || t.compare(i, key.size(), key) != 0)
        return std::nullopt;
      i = t.find_first_not_of(blanks, i + key.size());
      if (i == std::string::npos || t[i] != '=')
        return std::nullopt;
      const std::size_t begin = t.find_first_not_of(blanks, i + 1);
      const std::size_t end = begin == std::string::npos ? begin : t.find_first_not_of("0123456789", begin);
      if (begin == std::string::npos || end == begin ||
          (end != std::string::npos && t.find_first_not_of(blanks, end) != std::string::npos))
        return std::nullopt;
      return t.substr(begin, end - begin);
    }

    bool all_numbers(const std::string &line)
    {
      for (const char d : {'\t', ';', ','})
        {
          const auto cells = split_cells(line, d);
          if (cells.size() > 1 && std::all_of(cells.begin(), cells.end(), is_number))
            return true;
        }
      return is_number(csv_trim(line));
    }

    // Cells of a row; a trailing delimiter (an empty last cell) is tolerated.
    std::vector<std::string> row_cells(const std::string &text, const Header &h, const std::string &at)
    {
      std::vector<std::string> cells = split_cells(text, h.delimiter);
      if (cells.size() == h.cells.size() + 1 && cells.back().empty())
        cells.pop_back();
      if (cells.size() != h.cells.size())
        throw InputError(at + std::to_string(cells.size()) + " cells, the header has " + std::to_string(h.cells.size()));
      return cells;
    }

    // A number in a cell; with a semicolon or tab delimiter a decimal comma is read as a point.
    double cell_number(std::string cell, const Header &h, unsigned int q, const std::string &at)
    {
      if (h.delimiter != ',' && cell.find(',') != std::string::npos && cell.find('.') == std::string::npos)
        std::replace(cell.begin(), cell.end(), ',', '.');
      const double v = h.factor[q] * csv_number(cell, h.cells[h.column[q]], at);
      if (!std::isfinite(v)) // finite in the file's unit, beyond a double in the project's (e.g. 1e308 uN in nN)
        throw InputError(at + "column '" + h.cells[h.column[q]] + "': '" + cell + "' is out of range");
      return v;
    }

    void read_columns(Header &h, const std::string &at)
    {
      while (!h.cells.empty() && h.cells.back().empty())
        h.cells.pop_back();
      for (std::size_t c = 0; c < h.cells.size(); ++c)
        {
          if (h.cells[c] == "curve")
            {
              h.curve_column = int(c);
              continue;
            }
          const std::optional<CurveColumn> column = curve_column(h.cells[c], at);
          if (!column)
            continue;
          const unsigned int q = unsigned(column->quantity);
          if (h.column[q] >= 0)
            throw InputError(at + "two " + to_string(column->quantity) + " columns ('" + h.cells[h.column[q]] +
                             "' and '" + h.cells[c] + "')");
          h.column[q] = int(c);
          h.factor[q] = column->factor;
        }
      for (unsigned int q = 0; q < 3; ++q)
        if (h.column[q] < 0)
          throw InputError(at + "missing column '" + to_string(CurveQuantity(q)) + "_<unit>'");
    }
  } // namespace

  std::vector<IndentationCurve> read_indentation_curves(const std::string &file, const CurveMetadata &defaults)
  {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw InputError(file + ": cannot open the file");

    // The header: the first line naming at least two of the quantities; lines before it are a
    // preamble (the TriboScan export's declares its number of points).
    Header h;
    std::string text;
    std::size_t line_no = 0, points_line = 0;
    std::optional<std::size_t> declared_points;
    while (true)
      {
        if (!std::getline(in, text))
          throw InputError(file + (line_no == 0 ? std::string(": empty file (no header row)")
                                                : ": no header row naming the time, depth and force columns with their "
                                                  "units (e.g. 'time_s,depth_um,force_uN' or 'Time (s)', 'Depth (nm)', "
                                                  "'Load (uN)')"));
        ++line_no;
        if (line_no == 1 && text.compare(0, 3, "\xEF\xBB\xBF") == 0)
          text.erase(0, 3); // UTF-8 byte-order mark
        if (line_no == 1 && text.size() >= 2 && ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF')))
          throw InputError(file + ": UTF-16 text; export or save the file as UTF-8 or Latin-1 text");
        const std::string t = csv_trim(text);
        if (t.empty() || t[0] == '#')
          continue;
        if (const std::optional<std::string> declared = declared_count(t))
          {
            double count = 0;
            if (!parse_number(*declared, count) || count > 1e12)
              throw InputError(csv_where(file, line_no) + "'" + t + "' is not a count of rows");
            declared_points = std::size_t(count);
            points_line = line_no;
            continue;
          }
        const auto [delimiter, named] = header_delimiter(text);
        if (named >= 2)
          {
            h.line = line_no;
            h.delimiter = delimiter;
            for (const auto &cell : split_cells(text, delimiter))
              h.cells.push_back(ascii_micro(cell)); // messages quote the header in plain ASCII
            break;
          }
        if (all_numbers(text))
          throw InputError(csv_where(file, line_no) + "missing header row (first row is '" + t + "')");
      }
    read_columns(h, csv_where(file, h.line));

    std::vector<IndentationCurve> curves;
    std::map<std::string, std::size_t> by_name;
    std::size_t rows = 0;
    while (next_csv_line(in, text, line_no))
      {
        const std::string at = csv_where(file, line_no);
        const std::vector<std::string> cells = row_cells(text, h, at);
        const std::string name = h.curve_column >= 0 ? cells[h.curve_column] : file;
        if (name.empty())
          throw InputError(at + "empty curve name");
        auto found = by_name.find(name);
        if (found == by_name.end())
          {
            found = by_name.emplace(name, curves.size()).first;
            curves.emplace_back();
            IndentationCurve &c = curves.back();
            c.name = name;
            c.source = file;
            c.format = declared_points ? "TriboScan text export"
                       : h.delimiter == '\t' ? "tab-separated text"
                       : h.delimiter == ';' ? "semicolon-separated text" : "CSV";
            c.metadata = defaults;
          }
        IndentationCurve &curve = curves[found->second];
        double v[3];
        for (unsigned int q = 0; q < 3; ++q)
          v[q] = cell_number(cells[h.column[q]], h, q, at);
        if (!curve.time_s.empty() && !(v[0] > curve.time_s.back()))
          throw InputError(at + "time " + cells[h.column[0]] + " does not increase in curve '" + name + "'");
        curve.time_s.push_back(v[0]);
        curve.depth_um.push_back(v[1]);
        curve.force_nN.push_back(v[2]);
        curve.line.push_back(line_no);
        ++rows;
      }
    if (curves.empty())
      throw InputError(csv_where(file, line_no) + "no data rows after the header");
    if (declared_points && *declared_points != rows)
      throw InputError(csv_where(file, points_line) + "the export declares " + std::to_string(*declared_points) +
                       " points, the file holds " + std::to_string(rows) + " rows (a truncated or edited export?)");
    return curves;
  }
} // namespace jointcal
