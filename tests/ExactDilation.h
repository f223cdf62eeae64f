// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The exact solution of unloaded uniform growth on the humerus: with statically determinate
// supports it is stress-free, a dilation about the bottom face's centroid (averaged supports) or
// about the fixed bottom vertex plus the small rigid rotation the anti-rotation vertex allows
// (pinned supports). Shared by the humerus tests and the extremes matrix.

#include "forward/humerus/HumerusCycle.h"
#include "forward/humerus/HumerusCycleScene.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <utility>

namespace jointcal::exact
{
  // The area centroid of the bottom face (Gauss quadrature on its bilinear faces).
  inline dealii::Point<3> bottom_centroid(const dealii::Triangulation<3> &tria)
  {
    const dealii::FE_Q<3> fe(1);
    dealii::FEFaceValues<3> fv(fe, dealii::QGauss<2>(3), dealii::update_quadrature_points | dealii::update_JxW_values);
    dealii::Point<3> moment;
    double area = 0;
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == humerus_boundary::bottom)
          {
            fv.reinit(cell, f);
            for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
              moment += fv.JxW(q) * fv.quadrature_point(q), area += fv.JxW(q);
          }
    return moment / area;
  }

  // Largest distance of a surface's displacement from the stress-free growth x = X0 + ϑ R_z(ω)(X − X0),
  // and the largest exact displacement. Averaged supports: X0 the bottom centroid, ω = 0 (the mean
  // in-plane motion and rotation of the bottom vanish); pinned: X0 the fixed vertex, ω from u_x = 0
  // at the anti-rotation vertex.
  inline std::pair<double, double> distance_from_dilation(const HumerusCycleParameters &p, const SurfaceSample &surface,
                                                   const double growth)
  {
    dealii::Triangulation<3> tria;
    const HumerusCycleScene scene(p);
    scene.make_mesh(tria);
    dealii::Point<3> X0 = bottom_centroid(tria);
    double omega = 0;
    if (p.supports == HumerusSupports::pinned)
      {
        const auto [centre, A] = scene.support_vertices(tria);
        X0 = centre;
        const double ax = A[0] - X0[0], ay = A[1] - X0[1], alpha = std::atan2(ay, ax);
        omega = std::acos(ax / ((1 + growth) * std::hypot(ax, ay))) - alpha;
      }
    const double c = (1 + growth) * std::cos(omega), sn = (1 + growth) * std::sin(omega);
    double worst = 0, largest = 0;
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      {
        const dealii::Tensor<1, 3> d = surface.points[i] - X0;
        const dealii::Tensor<1, 3> exact({c * d[0] - sn * d[1] - d[0], sn * d[0] + c * d[1] - d[1], growth * d[2]});
        worst = std::max(worst, (surface.displacement[i] - exact).norm());
        largest = std::max(largest, exact.norm());
      }
    return {worst, largest};
  }
} // namespace jointcal::exact
