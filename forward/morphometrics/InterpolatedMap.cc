// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/morphometrics/InterpolatedMap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jointcal
{
  namespace
  {
    // Gives every grid node inside the triangle (three points of the map) the linear interpolant of
    // their h, keeping the larger where a node already holds a value.
    void rasterise(const MapPoint (&v)[3], std::vector<double> &h)
    {
      const unsigned int n = SurfaceMap::n_azimuth, m = SurfaceMap::n_height;
      const double s = SurfaceMap::bin_width();
      // Azimuths unwrapped from the first vertex, across the seam: differences of azimuths in
      // [−π, π] brought into [−π, π] (exactly std::remainder(d, 2π) there, at a fraction of its cost).
      const auto wrapped = [](const double d) { return d > M_PI ? d - 2 * M_PI : d < -M_PI ? d + 2 * M_PI : d; };
      const double X[3] = {v[0].X, v[0].X + wrapped(v[1].X - v[0].X), v[0].X + wrapped(v[2].X - v[0].X)};
      const double X_min = std::min({X[0], X[1], X[2]}), X_max = std::max({X[0], X[1], X[2]});
      if (X_max - X_min > 0.5 * M_PI)
        return; // it surrounds the pole: no azimuth is its own
      const double Y_min = std::min({v[0].Y, v[1].Y, v[2].Y}), Y_max = std::max({v[0].Y, v[1].Y, v[2].Y});
      const double det = (X[1] - X[0]) * (v[2].Y - v[0].Y) - (X[2] - X[0]) * (v[1].Y - v[0].Y);
      if (!(std::abs(det) > 0))
        return;
      // Columns: azimuth(i) = −π + (i + 1)s, on any turn; rows: Y_j = j s.
      const long k_from = long(std::ceil((X_min + M_PI) / s - 1)), k_to = long(std::floor((X_max + M_PI) / s - 1));
      const long j_from = std::max(0L, long(std::ceil(Y_min / s))), j_to = std::min(long(m) - 1, long(std::floor(Y_max / s)));
      const double tolerance = -1e-12;
      for (long k = k_from; k <= k_to; ++k)
        for (long j = j_from; j <= j_to; ++j)
          {
            const double x = -M_PI + (k + 1) * s - X[0], y = j * s - v[0].Y;
            const double l1 = (x * (v[2].Y - v[0].Y) - (X[2] - X[0]) * y) / det;
            const double l2 = ((X[1] - X[0]) * y - x * (v[1].Y - v[0].Y)) / det;
            const double l0 = 1 - l1 - l2;
            if (l0 < tolerance || l1 < tolerance || l2 < tolerance)
              continue;
            const double value = l0 * v[0].h + l1 * v[1].h + l2 * v[2].h;
            double &node = h[((k % long(n) + long(n)) % long(n)) * m + j];
            node = std::isnan(node) ? value : std::max(node, value);
          }
    }
  } // namespace

  SurfaceMap interpolated_surface_map(const std::vector<dealii::Point<3>> &vertices,
                                      const std::vector<Quadrilateral> &quads, const unsigned int lattice,
                                      const SurfaceMapOptions &o)
  {
    const std::vector<dealii::Point<3>> sampled = sample_quadrilaterals(vertices, quads, lattice);
    const PreparedSurface prepared = prepare_surface(sampled, o); // the frame from the lattice points
    SurfaceMap map;
    map.frame = prepared.frame;
    map.tilt_deg = prepared.tilt_deg;
    map.points_used = unsigned(prepared.points.size());
    map.h.assign(SurfaceMap::n_azimuth * SurfaceMap::n_height, std::numeric_limits<double>::quiet_NaN());

    std::vector<MapPoint> on_map(sampled.size());
    for (std::size_t k = 0; k < sampled.size(); ++k)
      on_map[k] = map_point(sampled[k], map.frame, o.shaft_height);
    const unsigned int L = lattice;
    for (std::size_t q = 0; q < quads.size(); ++q)
      for (unsigned int j = 0; j + 1 < L; ++j)
        for (unsigned int i = 0; i + 1 < L; ++i)
          {
            // The lattice square (i, j) of quadrilateral q, as sample_quadrilaterals lays it out.
            const std::size_t a = q * L * L + j * L + i, b = a + 1, c = a + L + 1, d = a + L;
            if (std::min({sampled[a][2], sampled[b][2], sampled[c][2], sampled[d][2]}) < prepared.trim_z)
              continue; // step 2: trimmed
            rasterise({on_map[a], on_map[b], on_map[c]}, map.h);
            rasterise({on_map[a], on_map[c], on_map[d]}, map.h);
          }
    fill_empty_bins(map.h);
    return map;
  }
} // namespace jointcal
