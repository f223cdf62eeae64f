// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/IndentationReader.h"

#include "forward/ParameterFile.h"
#include "forward/io/CsvCells.h"
#include "inverse/indentation/CurveColumns.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>

namespace jointcal
{
  namespace
  {
    // The header: its line, delimiter and cells (µ as u), each cell's unit (its own or the units
    // row's; empty: none) and the line of the units row (0: none).
    struct Header
    {
      std::size_t line = 0, units_line = 0;
      char delimiter = ',';
      std::vector<std::string> cells, units;
      int curve_column = -1;
    };

    // A chosen column: its index and the factor from its unit to s, µm or nN.
    struct Column
    {
      int index = -1;
      double factor = 1;
    };

    struct Row
    {
      std::size_t line;
      std::string text;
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
            named += names_curve_quantity(ascii_micro(cell));
          if (named > best.second)
            best = {d, named};
        }
      return best;
    }

    // A preamble line declaring the number of rows: `KEY SEP N` with SEP one of = : , ; tab. Read
    // by hand: std::regex recurses once per character and overflows the stack on a long line.
    struct DeclaredCount
    {
      std::string digits;
      bool triboscan = false; // the TriboScan export's `Number of Points = N`
    };

    std::optional<DeclaredCount> declared_count(const std::string &t)
    {
      static const std::string keys[] = {"number of points", "number of data points", "data points", "points",
                                         "number of samples", "samples", "number of rows"};
      const std::size_t sep = t.find_first_of("=:,;\t");
      if (sep == std::string::npos)
        return std::nullopt;
      const std::string key = lower_case(csv_trim(t.substr(0, sep)));
      if (std::find(std::begin(keys), std::end(keys), key) == std::end(keys))
        return std::nullopt;
      const std::size_t begin = t.find_first_not_of("=:,;\t ", sep);
      return DeclaredCount{csv_trim(t.substr(begin == std::string::npos ? t.size() : begin)),
                           key == "number of points" && t[sep] == '='};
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
      while (cells.size() > h.cells.size() && cells.back().empty())
        cells.pop_back();
      if (cells.size() != h.cells.size())
        throw InputError(at + std::to_string(cells.size()) + " cells, the header has " + std::to_string(h.cells.size()));
      return cells;
    }

    // A number in a cell; with a semicolon or tab delimiter a decimal comma is read as a point.
    std::optional<double> cell_value(std::string cell, const Header &h)
    {
      if (h.delimiter != ',' && cell.find(',') != std::string::npos && cell.find('.') == std::string::npos)
        std::replace(cell.begin(), cell.end(), ',', '.');
      double v;
      return !cell.empty() && parse_number(cell, v) && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
    }

    double cell_number(const std::string &cell, const Header &h, const Column &c, const std::string &at)
    {
      const std::optional<double> read = cell_value(cell, h);
      const double v = c.factor * (read ? *read : csv_number(cell, h.cells[c.index], at));
      if (!std::isfinite(v)) // finite in the file's unit, beyond a double in the project's (e.g. 1e308 uN in nN)
        throw InputError(at + "column '" + h.cells[c.index] + "': '" + cell + "' is out of range");
      return v;
    }

    // The row under the names gives their units: no cell is a number, and a quantity's unitless
    // cell holds one of its units.
    bool is_units_row(const std::vector<std::string> &cells, const Header &h)
    {
      if (std::any_of(cells.begin(), cells.end(), is_number))
        return false;
      for (std::size_t c = 0; c < std::min(cells.size(), h.cells.size()); ++c)
        {
          const NameAndUnit n = split_name_and_unit(h.cells[c]);
          const std::optional<CurveQuantity> q = quantity_named(n.name);
          if (q && n.unit.empty() && is_unit_of(*q, bare_unit(cells[c])))
            return true;
        }
      return false;
    }

    // Whether column c's values single it out for quantity q: a time that increases within each
    // curve, a depth or force that varies.
    bool data_single_out(const Header &h, const std::vector<Row> &rows, int c, CurveQuantity q, const std::string &file)
    {
      std::optional<double> first, previous;
      std::string previous_curve;
      bool varies = false;
      for (const Row &r : rows)
        {
          const std::vector<std::string> cells = row_cells(r.text, h, csv_where(file, r.line));
          const std::optional<double> v = cell_value(cells[c], h);
          if (!v)
            return false;
          const std::string curve = h.curve_column >= 0 ? cells[h.curve_column] : "";
          if (q == CurveQuantity::time && previous && curve == previous_curve && !(*v > *previous))
            return false;
          varies = varies || (first && *v != *first);
          first = first ? first : v;
          previous = v, previous_curve = curve;
        }
      return varies;
    }

    std::string quoted_list(const Header &h, const std::vector<int> &columns)
    {
      std::string list;
      for (const int c : columns)
        list += (list.empty() ? "'" : ", '") + h.cells[c] + "'";
      return list;
    }

    // The column of quantity q: the one chosen by name, the only one naming q, or the only one of
    // those the data single out (with a note).
    Column choose_column(const Header &h, const std::vector<Row> &rows, CurveQuantity q, const std::string &chosen,
                         const std::string &file, std::vector<std::string> &notes)
    {
      const std::string at = csv_where(file, h.line);
      auto column = [&](int c) {
        const bool from_units_row = h.units_line && split_name_and_unit(h.cells[c]).unit.empty();
        return Column{c, unit_factor(q, h.units[c], h.cells[c], csv_where(file, from_units_row ? h.units_line : h.line))};
      };
      if (!chosen.empty())
        {
          for (int c = 0; c < int(h.cells.size()); ++c)
            if (lower_case(h.cells[c]) == lower_case(chosen) || split_name_and_unit(h.cells[c]).name == lower_case(chosen))
              return column(c);
          std::vector<int> all(h.cells.size());
          for (int c = 0; c < int(all.size()); ++c)
            all[c] = c;
          throw InputError(at + "option --columns: no column '" + chosen + "' (the columns are " + quoted_list(h, all) + ")");
        }
      std::vector<int> candidates;
      for (int c = 0; c < int(h.cells.size()); ++c)
        if (c != h.curve_column && quantity_named(split_name_and_unit(h.cells[c]).name) == q)
          candidates.push_back(c);
      if (candidates.empty())
        throw InputError(at + "missing column '" + to_string(q) + "_<unit>' (or name it with --columns " + to_string(q) +
                         "=NAME)");
      if (candidates.size() == 1)
        return column(candidates.front());
      // The plain names before the synonyms (`Depth (nm)` before `Position (um)`).
      std::vector<int> primary;
      for (const int c : candidates)
        if (is_primary_name(split_name_and_unit(h.cells[c]).name))
          primary.push_back(c);
      if (primary.size() == 1)
        {
          notes.push_back(std::string(to_string(q)) + " from column '" + h.cells[primary.front()] + "' of " +
                          quoted_list(h, candidates) + " (its plain name)");
          return column(primary.front());
        }
      if (primary.size() > 1)
        candidates = primary;
      if (rows.empty())
        throw InputError(csv_where(file, std::max(h.line, h.units_line)) + "no data rows after the header");
      std::vector<int> singled;
      for (const int c : candidates)
        if (data_single_out(h, rows, c, q, file))
          singled.push_back(c);
      if (singled.size() != 1)
        throw InputError(at + "several " + to_string(q) + " columns (" + quoted_list(h, candidates) +
                         "); choose one with --columns " + to_string(q) + "=NAME");
      notes.push_back(std::string(to_string(q)) + " from column '" + h.cells[singled.front()] + "' of " +
                      quoted_list(h, candidates) + " (the only one that " +
                      (q == CurveQuantity::time ? "increases throughout" : "varies") + ")");
      return column(singled.front());
    }
  } // namespace

  std::vector<IndentationCurve> read_indentation_curves(const std::string &file, const CurveMetadata &defaults,
                                                        const std::array<std::string, 3> &columns)
  {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw InputError(file + ": cannot open the file");

    // The header: the first line naming at least two of the quantities; lines before it are a
    // preamble (which may declare the number of rows).
    Header h;
    std::string text;
    std::size_t line_no = 0, points_line = 0;
    std::optional<DeclaredCount> declared;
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
        if (const std::optional<DeclaredCount> d = declared_count(t))
          {
            double count = 0;
            if (d->digits.empty() || d->digits.find_first_not_of("0123456789") != std::string::npos ||
                !parse_number(d->digits, count) || count > 1e12)
              throw InputError(csv_where(file, line_no) + "'" + t + "' is not a count of rows");
            declared = d;
            points_line = line_no;
            continue;
          }
        const auto [delimiter, named] = header_delimiter(text);
        const bool chosen_here = std::any_of(columns.begin(), columns.end(), [&](const std::string &name) {
          return !name.empty() && lower_case(text).find(lower_case(name)) != std::string::npos;
        });
        if (named >= 2 || (named >= 1 && chosen_here))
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
    while (!h.cells.empty() && h.cells.back().empty())
      h.cells.pop_back();
    for (std::size_t c = 0; c < h.cells.size(); ++c)
      if (h.cells[c] == "curve")
        h.curve_column = int(c);

    // The rows; the first is the units row when it gives the names' units.
    std::vector<Row> rows;
    while (next_csv_line(in, text, line_no))
      rows.push_back({line_no, text});
    h.units.resize(h.cells.size());
    for (std::size_t c = 0; c < h.cells.size(); ++c)
      h.units[c] = split_name_and_unit(h.cells[c]).unit;
    if (!rows.empty())
      {
        std::vector<std::string> cells = split_cells(rows.front().text, h.delimiter);
        if (is_units_row(cells, h))
          {
            h.units_line = rows.front().line;
            for (std::size_t c = 0; c < std::min(cells.size(), h.cells.size()); ++c)
              if (h.units[c].empty())
                h.units[c] = bare_unit(cells[c]);
            rows.erase(rows.begin());
          }
      }
    std::vector<std::string> notes;
    Column column[3];
    for (unsigned int q = 0; q < 3; ++q)
      column[q] = choose_column(h, rows, CurveQuantity(q), columns[q], file, notes);

    const std::string format = declared && declared->triboscan ? "TriboScan text export"
                               : h.delimiter == '\t'           ? "tab-separated text"
                               : h.delimiter == ';'            ? "semicolon-separated text"
                                                               : "CSV";
    std::vector<IndentationCurve> curves;
    std::map<std::string, std::size_t> by_name;
    for (const Row &r : rows)
      {
        const std::string at = csv_where(file, r.line);
        const std::vector<std::string> cells = row_cells(r.text, h, at);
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
            c.format = format + (h.units_line ? " with a units row" : "");
            c.metadata = defaults;
            c.prepared.notes = notes;
          }
        IndentationCurve &curve = curves[found->second];
        double v[3];
        for (unsigned int q = 0; q < 3; ++q)
          v[q] = cell_number(cells[column[q].index], h, column[q], at);
        if (!curve.time_s.empty() && !(v[0] > curve.time_s.back()))
          throw InputError(at + "time " + cells[column[0].index] + " does not increase in curve '" + name + "'");
        curve.time_s.push_back(v[0]);
        curve.depth_um.push_back(v[1]);
        curve.force_nN.push_back(v[2]);
        curve.line.push_back(r.line);
      }
    if (curves.empty())
      throw InputError(csv_where(file, std::max(h.line, h.units_line)) + "no data rows after the header");
    if (declared && std::stoull(declared->digits) != rows.size())
      throw InputError(csv_where(file, points_line) + "the export declares " + declared->digits + " points, the file holds " +
                       std::to_string(rows.size()) + " rows (a truncated or edited export?)");
    return curves;
  }
} // namespace jointcal
