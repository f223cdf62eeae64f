// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Mandel's problem in plane strain, one quarter by symmetry: 0 ≤ x ≤ a (x = a drained and free),
// 0 ≤ z ≤ b, one element thick in y with u_y = 0 on both faces. A rigid impermeable platen on
// z = b carries a step force F per unit length (kPa·µm); its u_z dofs follow one master dof.

#include "forward/Scene.h"

namespace jointcal
{
  class MandelScene : public Scene<3>
  {
  public:
    MandelScene(double half_width, double half_height, unsigned int nx, unsigned int nz, double force_per_length,
                double end, std::vector<double> outputs)
      : a(half_width), b(half_height), nx(nx), nz(nz), F(force_per_length), end_(end), outputs_(std::move(outputs)) {}

    std::string name() const override { return "mandel"; }
    void make_mesh(dealii::Triangulation<3> &tria) const override;
    void constrain(const dealii::DoFHandler<3> &dof, double t, dealii::AffineConstraints<double> &c) const override;
    void add_nodal_forces(const dealii::DoFHandler<3> &dof, double t, dealii::Vector<double> &f) const override;
    double end_time() const override { return end_; }
    std::vector<double> output_times() const override { return outputs_; }
    double thickness() const { return a / nx; }

    const double a, b;
    const unsigned int nx, nz;
    const double F;

  private:
    double end_;
    std::vector<double> outputs_;
  };
} // namespace jointcal
