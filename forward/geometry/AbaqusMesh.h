// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Reader of Abaqus .inp hexahedral meshes (*NODE and *ELEMENT, TYPE=C3D8 sections; other
// keywords skipped), strict about the lines it reads: a malformed node or element line stops
// with an InputError "FILE:LINE: what is wrong".

#include <deal.II/grid/tria.h>

#include <string>

namespace jointcal
{
  struct AbaqusMeshInfo
  {
    unsigned int nodes = 0, elements = 0;
  };

  // Coordinates are multiplied by scale (the paper's Grid scale). Boundary ids are left at 0.
  AbaqusMeshInfo read_abaqus_mesh(const std::string &file, double scale, dealii::Triangulation<3> &tria);
} // namespace jointcal
