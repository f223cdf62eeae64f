// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/morphometrics/SurfaceInput.h"

#include "forward/ParameterFile.h"
#include "forward/io/Hdf5Probe.h"

#include <hdf5.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

namespace jointcal
{
  using dealii::Point;

  namespace
  {
    // A whitespace-separated token stream that knows its line, for messages.
    class Tokens
    {
    public:
      explicit Tokens(const std::string &file) : file_(file), in_(file)
      {
        if (!in_)
          throw InputError(file + ": cannot open the surface file");
      }
      bool next(std::string &token)
      {
        while (!(line_stream_ >> token))
          {
            std::string text;
            if (!std::getline(in_, text))
              return false;
            ++line_;
            line_stream_.clear();
            line_stream_.str(text);
          }
        return true;
      }
      std::string word(const char *what)
      {
        std::string t;
        if (!next(t))
          throw InputError(where() + "the file ends where " + what + " was expected");
        return t;
      }
      double number(const char *what)
      {
        const std::string t = word(what);
        double v = 0;
        if (!parse_number(t, v) || !std::isfinite(v))
          throw InputError(where() + "'" + t + "' is not a finite number (" + what + ")");
        return v;
      }
      // A count of items that follow (a non-negative integer).
      std::size_t count(const char *what)
      {
        const double v = number(what);
        if (v < 0 || v != std::floor(v) || v > 4e9)
          throw InputError(where() + std::to_string(v) + " is not a count (" + what + ")");
        return std::size_t(v);
      }
      std::string where() const { return file_ + ":" + std::to_string(line_) + ": "; }

    private:
      std::string file_;
      std::ifstream in_;
      std::istringstream line_stream_;
      std::size_t line_ = 0;
    };

  } // namespace

  QuadSurface read_vtk_quadrilaterals(const std::string &file, const double displacement_scale)
  {
    Tokens t(file);
    std::vector<Point<3>> x;
    std::vector<Quadrilateral> quads;
    std::vector<dealii::Tensor<1, 3>> u;
    for (std::string token; t.next(token);)
      if (token == "POINTS")
        {
          const std::size_t n = t.count("the number of points");
          t.word("the point type");
          x.clear(); // read one by one: a count larger than the file ends at its end, not in an allocation
          for (std::size_t k = 0; k < n; ++k)
            {
              Point<3> p;
              for (unsigned int d = 0; d < 3; ++d)
                p[d] = t.number("a coordinate");
              x.push_back(p);
            }
        }
      else if (token == "CELLS")
        {
          const std::size_t n = t.count("the number of cells");
          t.count("the size of the cell list");
          for (std::size_t c = 0; c < n; ++c)
            {
              if (t.number("a cell's vertex count") != 4)
                throw InputError(t.where() + "only quadrilateral cells (4 vertices) are supported");
              Quadrilateral q;
              for (auto &v : q)
                {
                  const double k = t.number("a vertex index");
                  if (k < 0 || k >= x.size() || k != std::floor(k))
                    throw InputError(t.where() + "vertex index " + std::to_string(k) + " is not one of the " +
                                     std::to_string(x.size()) + " points");
                  v = unsigned(k);
                }
              quads.push_back(q);
            }
        }
      else if (token == "displacement")
        {
          if (t.number("the displacement's components") != 3)
            throw InputError(t.where() + "the displacement field must have 3 components");
          const std::size_t n = t.count("the displacement's length");
          if (n != x.size())
            throw InputError(t.where() + "the displacement has " + std::to_string(n) + " values for " +
                             std::to_string(x.size()) + " points");
          t.word("the displacement's type");
          u.resize(x.size());
          for (auto &v : u)
            for (unsigned int d = 0; d < 3; ++d)
              v[d] = t.number("a displacement component");
        }
    if (x.empty() || quads.empty())
      throw InputError(file + ": no POINTS or no CELLS section (a legacy-VTK quadrilateral surface is expected)");
    if (displacement_scale != 0 && u.empty())
      throw InputError(file + ": a displacement scale is given but the file has no 'displacement' field");
    // A POINTS section given again after the cells or the displacement must still match them.
    if (!u.empty() && u.size() != x.size())
      throw InputError(file + ": the displacement has " + std::to_string(u.size()) + " values for the " +
                       std::to_string(x.size()) + " points of the last POINTS section");
    for (const auto &q : quads)
      for (const unsigned int v : q)
        if (v >= x.size())
          throw InputError(file + ": a cell uses vertex " + std::to_string(v) + ", beyond the " +
                           std::to_string(x.size()) + " points of the last POINTS section");
    for (std::size_t k = 0; k < u.size(); ++k)
      x[k] += displacement_scale * u[k];
    return {x, quads};
  }

  std::vector<Point<3>> read_vtk_surface(const std::string &file, const double displacement_scale,
                                         const unsigned int lattice)
  {
    const QuadSurface s = read_vtk_quadrilaterals(file, displacement_scale);
    return sample_quadrilaterals(s.vertices, s.quads, lattice);
  }

  std::vector<Point<3>> sample_quadrilaterals(const std::vector<Point<3>> &x, const std::vector<Quadrilateral> &quads,
                                              const unsigned int lattice)
  {
    std::vector<Point<3>> sampled;
    sampled.reserve(quads.size() * lattice * lattice);
    for (const auto &q : quads)
      for (unsigned int j = 0; j < lattice; ++j)
        for (unsigned int i = 0; i < lattice; ++i)
          {
            const double a = double(i) / (lattice - 1), b = double(j) / (lattice - 1);
            sampled.push_back(Point<3>((1 - a) * (1 - b) * x[q[0]] + a * (1 - b) * x[q[1]] + a * b * x[q[2]] +
                                       (1 - a) * b * x[q[3]]));
          }
    return sampled;
  }

  std::vector<Point<3>> read_point_cloud(const std::string &file, const std::string &dataset)
  {
    const Hdf5Dataset xyz = read_hdf5_dataset(file, dataset, "a point cloud of shape (points, 3)");
    if (xyz.shape.size() != 2 || xyz.shape[1] != 3)
      throw InputError(file + ": dataset '" + dataset + "' is " + xyz.shape_text() + ", a point cloud is (points) x 3");
    std::vector<Point<3>> p;
    for (std::size_t k = 0; k < xyz.shape[0]; ++k)
      {
        const double *x = &xyz.values[3 * k];
        if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
          p.emplace_back(x[0], x[1], x[2]);
      }
    return p;
  }

  SurfaceMap read_surface_map(const std::string &file, const std::string &dataset)
  {
    const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;
    const Hdf5Dataset h = read_hdf5_dataset(file, dataset, "a map of 209 x 152 bins");
    const bool published = h.shape == std::vector<hsize_t>{n, m}, flat = h.shape == std::vector<hsize_t>{n * m};
    if (!published && !flat)
      throw InputError(file + ": dataset '" + dataset + "' is " + h.shape_text() +
                       ", a map is 209 x 152 (azimuth x proximo-distal bins) or those 31768 values in a row");
    SurfaceMap map;
    map.h = h.values; // both in the order [i * 152 + j]
    return map;
  }

  void rotate_half_turn_about_z(std::vector<Point<3>> &points)
  {
    for (auto &p : points)
      p = Point<3>(-p[0], -p[1], p[2]);
  }
} // namespace jointcal
