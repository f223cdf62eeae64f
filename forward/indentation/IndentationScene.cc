// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/indentation/IndentationScene.h"

#include "forward/Constraints.h"

#include <deal.II/grid/grid_generator.h>

#include <algorithm>
#include <cmath>

namespace jointcal
{
  using namespace dealii;

  namespace
  {
    // Element sizes over [0, length]: `fine` up to `zone`, then growing by `grading`.
    std::vector<double> graded_steps(double length, double zone, double fine, double grading)
    {
      std::vector<double> steps;
      double x = 0, h = fine;
      while (x + 1e-9 < zone && x + h < length)
        steps.push_back(h), x += h;
      while (x + 1e-9 < length)
        {
          h *= grading;
          if (x + 1.5 * h > length)
            h = length - x;
          steps.push_back(h), x += h;
        }
      return steps;
    }
  } // namespace

  IndentationScene::IndentationScene(const RampHoldHistory &history, double end, std::vector<double> outputs,
                                     const IndentationGeometry &geometry, double contact_stiffness)
    : history_(history), end_(end), outputs_(std::move(outputs)), geometry_(geometry), stiffness_(contact_stiffness)
  {
    history_.contact_time_s = 0;
  }

  double IndentationScene::depth(double t) const
  {
    return std::clamp(history_.ramp_rate_um_per_s * t, 0.0, history_.hold_depth_um);
  }

  void IndentationScene::make_mesh(Triangulation<2> &tria) const
  {
    const IndentationGeometry &g = geometry_;
    const double zone = 1.5 * std::sqrt(history_.indenter_radius_um * history_.hold_depth_um);
    std::vector<double> dz = graded_steps(g.sample_thickness_um, zone, g.contact_element_um, g.grading);
    std::reverse(dz.begin(), dz.end()); // fine at the top surface z = 0
    GridGenerator::subdivided_hyper_rectangle(
      tria, {graded_steps(g.sample_radius_um, zone, g.contact_element_um, g.grading), dz},
      Point<2>(0, -g.sample_thickness_um), Point<2>(g.sample_radius_um, 0), true);
  }

  void IndentationScene::constrain(const DoFHandler<2> &dof, double, AffineConstraints<double> &c) const
  {
    constrain_component(dof, axis, axisymmetric::ur, 0.0, c);
    constrain_component(dof, substrate, axisymmetric::ur, 0.0, c);
    constrain_component(dof, substrate, axisymmetric::uz, 0.0, c);
    drain(dof, rim, c);
  }

  // Penalty contact with the sphere of centre (0, R − d): gap g = |x − c| − R; where g < 0 the
  // surface is pushed out along n = (x − c)/|x − c| with t = −ε g n, and is sealed.
  SurfaceResponse<2> IndentationScene::surface_response(const Point<2> &, const Point<2> &x, double, double t) const
  {
    const double R = history_.indenter_radius_um;
    const Point<2> centre(0.0, R - depth(t));
    const Tensor<1, 2> v = x - centre;
    const double rho = v.norm(), gap = rho - R;
    SurfaceResponse<2> r;
    if (gap >= 0)
      {
        r.drained = true;
        return r;
      }
    const Tensor<1, 2> n = v / rho;
    r.traction = -stiffness_ * gap * n;
    // ∂t/∂x = −ε [n ⊗ n + g (I − n ⊗ n)/ρ]
    const Tensor<2, 2> nn = outer_product(n, n);
    r.dtraction_dx = -stiffness_ * (nn + (gap / rho) * (unit_symmetric_tensor<2>() - nn));
    return r;
  }

  std::vector<double> IndentationScene::output_times() const
  {
    std::vector<double> times = outputs_;
    times.push_back(history_.ramp_end_s() - history_.contact_time_s); // the kink of the depth history
    return times;
  }
} // namespace jointcal
