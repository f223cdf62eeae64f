// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/morphometrics/MapRegions.h"

#include "forward/morphometrics/SurfaceMap.h"

#include <cmath>
#include <complex>
#include <map>
#include <numeric>
#include <stdexcept>

namespace jointcal
{
  namespace
  {
    struct UnionFind
    {
      std::vector<unsigned int> parent;
      explicit UnionFind(unsigned int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
      unsigned int find(unsigned int a) { return parent[a] == a ? a : parent[a] = find(parent[a]); }
      void join(unsigned int a, unsigned int b) { parent[find(a)] = find(b); }
    };

    // Area and ∫ f of {f > 0} on a triangle of area A with linear f (vertex values f).
    void clip(const double f[3], double A, double &area, double &integral)
    {
      unsigned int positive = 0;
      for (unsigned int k = 0; k < 3; ++k)
        positive += f[k] > 0;
      area = integral = 0;
      if (positive == 0)
        return;
      if (positive == 3)
        {
          area = A;
          integral = A * (f[0] + f[1] + f[2]) / 3;
          return;
        }
      // The lone vertex (positive when one is, negative when two are) cuts a corner triangle.
      unsigned int lone = 0;
      for (unsigned int k = 0; k < 3; ++k)
        if ((f[k] > 0) == (positive == 1))
          lone = k;
      const double a = f[lone], b = f[(lone + 1) % 3], c = f[(lone + 2) % 3];
      const double corner_area = A * a * a / ((a - b) * (a - c)), corner_integral = corner_area * a / 3;
      if (positive == 1)
        area = corner_area, integral = corner_integral;
      else
        area = A - corner_area, integral = A * (f[0] + f[1] + f[2]) / 3 - corner_integral;
    }

    // A triangle of the map: its vertices' columns and rows (column n is column 0 again).
    struct Triangle
    {
      unsigned int i[3], j[3];
    };

    // The two triangles of every square (columns i, i + 1, rows j, j + 1) whose four bins hold
    // data, split along its diagonal; periodic in azimuth (step 8).
    std::vector<Triangle> data_triangles(const std::vector<double> &h)
    {
      const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;
      std::vector<Triangle> triangles;
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j + 1 < m; ++j)
          {
            const unsigned int right = (i + 1) % n;
            if (std::isnan(h[i * m + j]) || std::isnan(h[right * m + j]) || std::isnan(h[i * m + j + 1]) ||
                std::isnan(h[right * m + j + 1]))
              continue;
            triangles.push_back({{i, right, right}, {j, j, j + 1}});
            triangles.push_back({{i, right, i}, {j, j + 1, j + 1}});
          }
      return triangles;
    }
  } // namespace

  std::vector<MapRegion> map_regions(const std::vector<double> &h, const double level)
  {
    const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;
    if (h.size() != n * m)
      throw std::invalid_argument("map_regions: a map has 209 x 152 bins");
    const double sign = level >= 0 ? 1.0 : -1.0, s = SurfaceMap::bin_width();
    const std::vector<Triangle> triangles = data_triangles(h);
    auto inside = [&](unsigned int k) { return sign * (h[k] - level); }; // > 0 inside a region

    // Step 8: the bins inside, connected through the triangles they share.
    UnionFind regions(n * m);
    for (const auto &t : triangles)
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = a + 1; b < 3; ++b)
          if (inside(t.i[a] * m + t.j[a]) > 0 && inside(t.i[b] * m + t.j[b]) > 0)
            regions.join(t.i[a] * m + t.j[a], t.i[b] * m + t.j[b]);

    // Step 10: the clipped area and ∫ (h − level) of every triangle, summed per region.
    struct Sum
    {
      double area = 0, integral = 0, height = 0;
      std::complex<double> direction;
      bool touches_proximal_edge = false;
    };
    std::map<unsigned int, Sum> sums;
    for (const auto &t : triangles)
      {
        double values[3], area, integral;
        int label = -1;
        bool on_edge = false;
        for (unsigned int k = 0; k < 3; ++k)
          {
            values[k] = inside(t.i[k] * m + t.j[k]);
            if (values[k] > 0)
              {
                label = int(regions.find(t.i[k] * m + t.j[k]));
                on_edge = on_edge || t.j[k] == 0 || std::isnan(h[t.i[k] * m + t.j[k] - 1]);
              }
          }
        if (label < 0)
          continue;
        clip(values, 0.5 * s * s, area, integral);
        // The centroid of the triangle, its azimuth taken across the seam from its first vertex.
        const double azimuth = SurfaceMap::azimuth(t.i[0]) +
                               s * (std::remainder(double(t.i[1]) - t.i[0], n) + std::remainder(double(t.i[2]) - t.i[0], n)) / 3;
        const double height = SurfaceMap::height(t.j[0]) + s * ((double(t.j[1]) - t.j[0]) + (double(t.j[2]) - t.j[0])) / 3;
        Sum &sum = sums[unsigned(label)];
        sum.area += area;
        sum.integral += integral;
        sum.height += area * height;
        sum.direction += area * std::polar(1.0, azimuth);
        sum.touches_proximal_edge = sum.touches_proximal_edge || on_edge;
      }

    std::vector<MapRegion> result;
    for (const auto &[label, sum] : sums)
      if (sum.area > 0)
        result.push_back({level, sum.area, sign * sum.integral, std::arg(sum.direction) * 180 / M_PI,
                          sum.height / sum.area, sum.touches_proximal_edge});
    return result;
  }
} // namespace jointcal
