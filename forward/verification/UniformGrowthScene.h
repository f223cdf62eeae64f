// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Uniform growth of a cube of side 1 µm (docs/model.md (M41)–(M42)). Free: symmetry rollers on three
// faces, everything else free and drained, so F = ϑI exactly. Confined: zero normal displacement
// on all faces, drained on top, so F = I, Je = ϑ⁻³ and the stress is hydrostatic. Growth is
// active after the first step for growth_steps steps; growth-free steps follow, over which
// the pressure of the last increment drains away (each step is ≫ the drainage time of the cube).

#include "forward/Scene.h"

namespace jointcal
{
  class UniformGrowthScene : public Scene<3>
  {
  public:
    UniformGrowthScene(bool confined, unsigned int elements, double dt, unsigned int growth_steps)
      : confined(confined), n(elements), dt(dt), growth_steps(growth_steps) {}

    std::string name() const override { return confined ? "confined-growth" : "free-growth"; }
    void make_mesh(dealii::Triangulation<3> &tria) const override;
    void constrain(const dealii::DoFHandler<3> &dof, double t, dealii::AffineConstraints<double> &c) const override;
    double end_time() const override { return (growth_steps + 1 + relaxation_steps) * dt; }
    std::vector<double> output_times() const override;
    // No growth in the first (set-up) step nor in the relaxation steps.
    bool growth_active(double, double t_end) const override
    {
      return t_end > 1.5 * dt && t_end < (growth_steps + 1.5) * dt;
    }

    const bool confined;
    const unsigned int n;
    const double dt;
    const unsigned int growth_steps;
    static constexpr unsigned int relaxation_steps = 8;
  };
} // namespace jointcal
