// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/indentation/IndentationModel.h"

#include "forward/ParameterFile.h"

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>

namespace jointcal
{
  void IndentationFeOptions::validate() const
  {
    require_positive("option --element (contact element size) [um]", geometry.contact_element_um);
    require_positive("option --sample-radius [um]", geometry.sample_radius_um);
    require_positive("option --thickness (sample thickness) [um]", geometry.sample_thickness_um);
    require_positive("option --penalty", contact_penalty);
    require_positive("option --first-step [s]", time_step);
    require_positive("FE maximum time step [s]", max_time_step);
    if (!(geometry.grading >= 1.0))
      throw InputError("FE mesh grading = " + std::to_string(geometry.grading) + " must be at least 1");
    if (ramp_outputs == 0 || hold_outputs == 0)
      throw InputError("FE force samples: at least one on the ramp and one on the hold");
  }

  IndentationForceCurve fe_indentation_curve(const MaterialParameters &m, const RampHoldHistory &history_in,
                                             const double hold_s, const IndentationFeOptions &o)
  {
    o.validate();
    RampHoldHistory history = history_in;
    history.contact_time_s = 0;
    const double ramp = history.ramp_end_s(), end = ramp + hold_s;
    std::vector<double> outputs;
    for (unsigned int i = 1; i <= o.ramp_outputs; ++i)
      outputs.push_back(ramp * i / o.ramp_outputs);
    const double first = ramp / o.ramp_outputs; // hold samples spaced geometrically from the ramp's spacing
    for (unsigned int i = 1; i <= o.hold_outputs; ++i)
      outputs.push_back(ramp + first * std::pow(hold_s / first, double(i) / o.hold_outputs));

    const double stiffness = o.contact_penalty * m.aggregate_modulus() / o.geometry.contact_element_um;
    const IndentationScene scene(history, end, outputs, o.geometry, stiffness);
    SolverParameters s;
    s.time_step = o.time_step;
    s.max_time_step = o.max_time_step;
    s.adaptive_time_step = true;
    s.residual_line_search = true; // the contact zone changes within Newton iterations
    s.verbose = o.verbose;
    dealii::Timer timer;
    BiphasicSolver<2> solver(scene, m, GrowthParameters{}, s);
    IndentationForceCurve curve;
    curve.time_s.push_back(0);
    curve.force_nN.push_back(0);
    solver.run([&](const BiphasicSolver<2> &sv) {
      curve.time_s.push_back(sv.time());
      curve.force_nN.push_back(-sv.surface_force()[1]);
    });
    curve.statistics = solver.statistics();
    curve.dofs = solver.dof_handler().n_dofs();
    curve.seconds = timer.wall_time();
    return curve;
  }

  // Monotone cubic (Fritsch–Carlson) interpolation of the sampled force.
  double IndentationForceCurve::force_at(const double t) const
  {
    if (t <= time_s.front())
      return 0.0;
    if (t >= time_s.back())
      return force_nN.back();
    const std::size_t k = std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin() - 1;
    auto slope = [&](std::size_t i) { return (force_nN[i + 1] - force_nN[i]) / (time_s[i + 1] - time_s[i]); };
    auto tangent = [&](std::size_t i) {
      if (i == 0)
        return slope(0);
      if (i + 1 == time_s.size())
        return slope(i - 1);
      const double a = slope(i - 1), b = slope(i);
      return a * b <= 0 ? 0.0 : 2.0 / (1.0 / a + 1.0 / b); // harmonic mean keeps the monotonicity
    };
    const double h = time_s[k + 1] - time_s[k], x = (t - time_s[k]) / h;
    const double h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x), h01 = x * x * (3 - 2 * x),
                 h11 = x * x * (x - 1);
    return h00 * force_nN[k] + h10 * h * tangent(k) + h01 * force_nN[k + 1] + h11 * h * tangent(k + 1);
  }
} // namespace jointcal
