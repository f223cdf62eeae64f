// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Benchmark (not a test): the two maps of one surface with connectivity, measured in one run: the
// lattice points binned (SurfaceMap, as the FE shapes were mapped before) against the lattice
// triangles interpolated onto the map's grid (InterpolatedMap), each followed by the shape metrics;
// their metrics side by side, and how each moves when the surface is turned about its axis by a
// hundredth of a bin at a time (the binned map jumps, the interpolated one drifts smoothly).
// Usage: jointcal_bench_shape_maps SURFACE.vtk [repetitions, default 10] (FE frame, e.g. the 17-dpa surface)
#include "forward/morphometrics/EpicondyleMetrics.h"
#include "forward/morphometrics/InterpolatedMap.h"
#include "forward/morphometrics/SurfaceInput.h"

#include <deal.II/base/timer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace jointcal;

int main(int argc, char **argv)
{
  if (argc < 2)
    {
      std::fprintf(stderr, "usage: %s SURFACE.vtk [repetitions]\n", argv[0]);
      return 2;
    }
  const unsigned int repetitions = argc > 2 ? unsigned(std::atoi(argv[2])) : 10;
  QuadSurface surface = read_vtk_quadrilaterals(argv[1], 0.0);
  rotate_half_turn_about_z(surface.vertices);
  const SurfaceMapOptions options;
  const auto binned = [&](const std::vector<dealii::Point<3>> &v) {
    return epicondyle_metrics(surface_map(sample_quadrilaterals(v, surface.quads, 11), options));
  };
  const auto interpolated = [&](const std::vector<dealii::Point<3>> &v) {
    return epicondyle_metrics(interpolated_surface_map(v, surface.quads, 11, options));
  };
  double seconds[2] = {0, 0};
  EpicondyleMetrics m[2];
  for (unsigned int k = 0; k < repetitions; ++k)
    for (int way = 0; way < 2; ++way)
      {
        dealii::Timer timer;
        m[way] = way == 0 ? binned(surface.vertices) : interpolated(surface.vertices);
        seconds[way] += timer.wall_time() / repetitions;
      }
  std::printf("%zu quadrilaterals, 11 x 11 lattice each; %u repetitions\n", surface.quads.size(), repetitions);
  std::printf("map and metrics: binned %.3f s, interpolated %.3f s (ratio %.2f)\n", seconds[0], seconds[1],
              seconds[1] / seconds[0]);
  std::printf("%-22s %12s %12s\n", "feature area [R2]", "binned", "interpolated");
  for (std::size_t f = 0; f < m[0].features.size(); ++f)
    std::printf("%-22s %12.4f %12.4f\n", m[0].features[f].name.c_str(), m[0].features[f].area, m[1].features[f].area);

  // Turned by 0.01 bin at a time: the largest and the mean step of the medial epicondyle's area.
  const double bin = 2 * M_PI / 209;
  for (int way = 0; way < 2; ++way)
    {
      double previous = 0, largest = 0, mean = 0;
      const int turns = 20;
      for (int k = 0; k <= turns; ++k)
        {
          std::vector<dealii::Point<3>> v = surface.vertices;
          const double a = 0.01 * k * bin, c = std::cos(a), s = std::sin(a);
          for (auto &x : v)
            x = dealii::Point<3>(c * x[0] - s * x[1], s * x[0] + c * x[1], x[2]);
          const double area = (way == 0 ? binned(v) : interpolated(v)).feature("medial_epicondyle").area;
          if (k > 0)
            largest = std::max(largest, std::abs(area - previous)), mean += std::abs(area - previous) / turns;
          previous = area;
        }
      std::printf("%s: turned 20 x 0.01 bin, medial area steps: largest %.2e, mean %.2e R2 (largest/mean %.1f)\n",
                  way == 0 ? "binned" : "interpolated", largest, mean, largest / mean);
    }
  return 0;
}
