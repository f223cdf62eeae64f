// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// An idealised humerus: a cylindrical shaft of radius R along z from z = −L to 0, capped by a
// rounded head above z = 0 (µm). 20 hexahedra per cross-section, `layers` layers along z of which
// `cap_layers` form the head, with an optional medial bump. Boundary ids: bottom (z = −L) 0,
// shaft 1, head 2.

#include <deal.II/grid/tria.h>

namespace jointcal
{
  struct IdealisedHumerusGeometry
  {
    double radius = 250.0;        // R [µm] (the real mesh: 100 µm × Grid scale 2.5)
    double shaft_length = 1000.0; // L [µm]
    unsigned int layers = 26;     // 20 × 26 = 520 hexahedra, 675 vertices: the size of the paper's mesh
    unsigned int cap_layers = 6;
    double medial_bump = 0;       // height of the medial epicondyle [R] (the humerus scene's default: 0.35)
  };

  namespace boundary
  {
    constexpr unsigned int bottom = 0, shaft = 1, head = 2;
  }

  void make_idealised_humerus(dealii::Triangulation<3> &tria, const IdealisedHumerusGeometry &g);
} // namespace jointcal
