// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/geometry/IdealisedHumerusMesh.h"

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <cmath>

namespace jointcal
{
  using namespace dealii;

  void make_idealised_humerus(Triangulation<3> &tria, const IdealisedHumerusGeometry &g)
  {
    const double R = g.radius, cap = R; // the head rises about one radius above z = 0
    const double shaft_layers = g.layers - g.cap_layers;
    // The unit disc (a centre square and four cells around it, refined once: 20 cells), extruded
    // into layers of unit height, then mapped: the shaft keeps its radius, the head narrows and
    // rises like a sphere and ends in a domed top face short of the pole (no degenerate cells).
    Triangulation<2> disc;
    GridGenerator::hyper_ball(disc, Point<2>(), 1.0);
    disc.refine_global(1); // with the ball's manifolds, so that the new boundary vertices lie on the circle
    disc.reset_all_manifolds();
    GridGenerator::extrude_triangulation(disc, g.layers + 1, g.layers, tria);
    GridTools::transform(
      [&](const Point<3> &p) {
        const double x = p[0], y = p[1];
        double z, scale = R;
        if (p[2] <= shaft_layers)
          z = -g.shaft_length * (1 - p[2] / shaft_layers);
        else
          {
            const double s = (p[2] - shaft_layers) / g.cap_layers; // 0 … 1 over the head
            const double polar = s * 0.3 * M_PI;
            scale = R * std::cos(polar);
            z = cap * std::sin(polar) + (1 - x * x - y * y) * 0.35 * cap * s;
          }
        // The medial epicondyle: a radial Gaussian bump on the +y side (the ulna side in the
        // paper's FE frame), centred 0.4 R below the head.
        const double azimuth = std::atan2(y, x), d_azimuth = std::remainder(azimuth - M_PI / 2, 2 * M_PI),
                     d_height = (z + 0.4 * R) / R;
        scale *= 1 + g.medial_bump * std::exp(-(d_azimuth * d_azimuth + d_height * d_height) / (2 * 0.35 * 0.35));
        return Point<3>(scale * x, scale * y, z);
      },
      tria);
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const Point<3> c = cell->face(f)->center();
            cell->face(f)->set_boundary_id(std::abs(c[2] + g.shaft_length) < 1e-9 ? boundary::bottom
                                           : c[2] < 0                            ? boundary::shaft
                                                                                 : boundary::head);
          }
  }
} // namespace jointcal
