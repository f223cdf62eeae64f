// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Unconfined compression of a disc (Armstrong, Lai & Mow 1984), axisymmetric: radius a, height h
// between frictionless impermeable platens, the top platen moved down by ε h over t_ramp and held.
// The rim is free and drained, or sealed (then the disc stays undrained).
// Boundaries: 0 axis (u_r = 0), 1 rim, 2 bottom platen (u_z = 0), 3 top platen.

#include "forward/Scene.h"

namespace jointcal
{
  class UnconfinedCompressionScene : public Scene<2>
  {
  public:
    static constexpr dealii::types::boundary_id axis = 0, rim = 1, bottom = 2, top = 3;

    UnconfinedCompressionScene(double radius, double height, unsigned int radial_elements, unsigned int axial_elements,
                               double strain, double ramp_time, double end, std::vector<double> outputs, bool sealed)
      : a(radius), h(height), nr(radial_elements), nz(axial_elements), strain(strain), ramp_time(ramp_time)
      , end_(end), outputs_(std::move(outputs)), sealed_(sealed)
    {}

    std::string name() const override { return "unconfined"; }
    void make_mesh(dealii::Triangulation<2> &tria) const override;
    void constrain(const dealii::DoFHandler<2> &dof, double t, dealii::AffineConstraints<double> &c) const override;
    double end_time() const override { return end_; }
    std::vector<double> output_times() const override;

    const double a, h;
    const unsigned int nr, nz;
    const double strain, ramp_time;

  private:
    double end_;
    std::vector<double> outputs_;
    bool sealed_;
  };
} // namespace jointcal
