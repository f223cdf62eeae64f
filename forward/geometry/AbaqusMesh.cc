// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/geometry/AbaqusMesh.h"

#include "forward/ParameterFile.h"

#include <deal.II/grid/grid_reordering.h>
#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace jointcal
{
  namespace
  {
    std::string trimmed(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t\r");
      const auto e = s.find_last_not_of(" \t\r");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    }

    std::string upper(std::string s)
    {
      std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
      return s;
    }

    std::vector<std::string> fields(const std::string &line)
    {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');)
        f.push_back(trimmed(cell));
      if (!f.empty() && f.back().empty())
        f.pop_back(); // a trailing comma
      return f;
    }

    bool integer(const std::string &s, long &v)
    {
      if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
        return false; // (18 digits always fit a long)
      v = std::stol(s);
      return true;
    }

    bool real(const std::string &s, double &v) { return parse_number(s, v) && std::isfinite(v); }

    // What a deal.II exception says, on one line: its additional information, else its name.
    std::string reason(const dealii::ExceptionBase &e)
    {
      const std::string what = e.what(), mark = "Additional information:";
      const auto from = what.find(mark);
      std::string text = from == std::string::npos ? e.get_exc_name() : what.substr(from + mark.size());
      text = text.substr(0, text.find("Stacktrace:"));
      std::string out;
      for (const char c : text)
        if (std::isspace(static_cast<unsigned char>(c)))
          {
            if (!out.empty() && out.back() != ' ')
              out += ' ';
          }
        else
          out += c;
      return trimmed(out);
    }
  } // namespace

  AbaqusMeshInfo read_abaqus_mesh(const std::string &file, const double scale, dealii::Triangulation<3> &tria)
  {
    std::ifstream in(file);
    if (!in)
      throw InputError(file + ": cannot open the mesh file");
    enum class Section { none, nodes, hexahedra, other } section = Section::none;
    std::map<long, unsigned int> node_index; // Abaqus id → vertex number
    std::vector<dealii::Point<3>> vertices;
    std::vector<dealii::CellData<3>> cells;
    std::string text;
    for (std::size_t line = 1; std::getline(in, text); ++line)
      {
        const std::string at = file + ":" + std::to_string(line) + ": ";
        const std::string t = trimmed(text);
        if (t.empty() || t.rfind("**", 0) == 0)
          continue;
        if (t[0] == '*')
          {
            const std::string key = upper(t);
            if (key.rfind("*NODE", 0) == 0 && (key.size() == 5 || key[5] == ',' || key[5] == ' '))
              section = Section::nodes;
            else if (key.rfind("*ELEMENT", 0) == 0)
              {
                if (key.find("TYPE=C3D8") == std::string::npos || key.find("TYPE=C3D8R") != std::string::npos ||
                    key.find("TYPE=C3D8I") != std::string::npos)
                  throw InputError(at + "unsupported element type in '" + t + "' (only TYPE=C3D8 hexahedra)");
                section = Section::hexahedra;
              }
            else
              section = Section::other;
            continue;
          }
        const std::vector<std::string> f = fields(t);
        long id = 0;
        if (section == Section::nodes)
          {
            dealii::Point<3> x;
            bool ok = f.size() == 4 && integer(f[0], id);
            for (unsigned int d = 0; ok && d < 3; ++d)
              ok = real(f[d + 1], x[d]);
            if (!ok)
              throw InputError(at + "a node line must be 'id, x, y, z' (got '" + t + "')");
            if (!node_index.emplace(id, unsigned(vertices.size())).second)
              throw InputError(at + "node " + std::to_string(id) + " is defined twice");
            x *= scale;
            if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
              throw InputError(at + "node " + std::to_string(id) + " lies beyond a double after the scale " +
                               std::to_string(scale) + " (got '" + t + "')");
            vertices.push_back(x);
          }
        else if (section == Section::hexahedra)
          {
            if (f.size() != 9 || !integer(f[0], id))
              throw InputError(at + "a C3D8 element line must be 'id' and 8 node ids (got '" + t + "')");
            dealii::CellData<3> cell;
            // Abaqus numbers the bottom face counter-clockwise, deal.II lexicographically.
            static const unsigned int to_dealii[8] = {0, 1, 3, 2, 4, 5, 7, 6};
            for (unsigned int v = 0; v < 8; ++v)
              {
                long node = 0;
                if (!integer(f[v + 1], node))
                  throw InputError(at + "node id '" + f[v + 1] + "' of element " + f[0] + " is not an integer");
                const auto found = node_index.find(node);
                if (found == node_index.end())
                  throw InputError(at + "element " + f[0] + " uses node " + f[v + 1] + ", which no *NODE line defines");
                cell.vertices[to_dealii[v]] = found->second;
              }
            cells.push_back(cell);
          }
      }
    if (vertices.empty())
      throw InputError(file + ": no *NODE section");
    if (cells.empty())
      throw InputError(file + ": no *ELEMENT, TYPE=C3D8 section");

    try
      {
        dealii::GridTools::invert_all_negative_measure_cells(vertices, cells);
        dealii::GridTools::consistently_order_cells(cells);
        tria.create_triangulation(vertices, cells, dealii::SubCellData());
      }
    catch (const dealii::ExceptionBase &e) // a twisted or degenerate element, faces that do not match
      {
        tria.clear();
        throw InputError(file + ": the elements do not make a valid hexahedral mesh (" + reason(e) + ")");
      }
    return {unsigned(vertices.size()), unsigned(cells.size())};
  }
} // namespace jointcal
