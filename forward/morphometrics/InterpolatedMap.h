// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// docs/morphometrics.md steps 1–7 for a surface with connectivity (the FE model's shapes, a VTK surface): h on the map's
// fixed grid interpolated from the surface, not the points binned. Each quadrilateral's n × n
// bilinear lattice (step 1) is split into triangles; each triangle, unwrapped onto the map (step
// 6), gives every grid node it covers the linear interpolant of its vertices' h. Where sheets of
// the surface overlap on the map (an overhang), a node takes the outermost, the largest h. The
// nodes no triangle covers (about the cap's pole, where a triangle's azimuths spread over more
// than 90° and it is left out) are filled as step 7 fills empty bins.
//
// The map is then continuous in the surface's vertices: a node's value changes continuously while
// it stays in one triangle, and where it passes into the next the two agree on their shared edge.
// Binning is not: a point crossing a bin boundary moves its h from one bin's mean to another's.

#include "forward/morphometrics/SurfaceInput.h"
#include "forward/morphometrics/SurfaceMap.h"

#include <deal.II/base/point.h>

#include <vector>

namespace jointcal
{
  // The map of the quadrilateral surface (vertices, quads), sampled on `lattice` points per edge.
  SurfaceMap interpolated_surface_map(const std::vector<dealii::Point<3>> &vertices,
                                      const std::vector<Quadrilateral> &quads, unsigned int lattice,
                                      const SurfaceMapOptions &options);
} // namespace jointcal
