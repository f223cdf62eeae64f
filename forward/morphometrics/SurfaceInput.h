// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Surfaces for the shape metrics: a legacy-VTK quadrilateral surface (the published layout, with
// an optional `displacement` point field), sampled on an n × n bilinear lattice per quadrilateral
// (docs/morphometrics.md step 1), or a point cloud from an HDF5 dataset of shape (points, 3); and an
// existing map (docs/morphometrics.md, Inputs).

#include "forward/morphometrics/SurfaceMap.h"

#include <deal.II/base/point.h>

#include <array>
#include <string>
#include <vector>

namespace jointcal
{
  using Quadrilateral = std::array<unsigned int, 4>; // vertex indices, counter-clockwise

  // The n × n bilinear lattice of every quadrilateral (docs/morphometrics.md step 1).
  std::vector<dealii::Point<3>> sample_quadrilaterals(const std::vector<dealii::Point<3>> &vertices,
                                                      const std::vector<Quadrilateral> &quads, unsigned int lattice);
  // A surface with its connectivity: vertices and their quadrilaterals.
  struct QuadSurface
  {
    std::vector<dealii::Point<3>> vertices;
    std::vector<Quadrilateral> quads;
  };
  // Vertices X + displacement_scale · u; throws InputError "FILE:LINE: ..." for malformed files.
  QuadSurface read_vtk_quadrilaterals(const std::string &file, double displacement_scale);
  // The same, sampled on the n × n lattice of every quadrilateral.
  std::vector<dealii::Point<3>> read_vtk_surface(const std::string &file, double displacement_scale,
                                                 unsigned int lattice = 11);
  // Throw InputError "FILE: ..." naming the dataset when it is missing, unreadable or of another shape.
  std::vector<dealii::Point<3>> read_point_cloud(const std::string &file, const std::string &dataset);
  // A 209 × 152 dataset in the layout of data/maps/heatmap_means.h5 (NaN = empty bin),
  // or its 31768 values in a row (h[i * 152 + j], as `morphometrics` and `fit-growth` write maps),
  // taken as it is (steps 8–10 only: no filling); no frame (radius 0).
  SurfaceMap read_surface_map(const std::string &file, const std::string &dataset);
  // The paper's FE frame → the aligned frame of the metrics: 180° about z.
  void rotate_half_turn_about_z(std::vector<dealii::Point<3>> &points);
} // namespace jointcal
