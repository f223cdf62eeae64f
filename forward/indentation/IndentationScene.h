// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Axisymmetric indentation of a cylindrical sample (radius W, thickness H, surface at z = 0) by a
// rigid sphere of radius R moved down to depth d(t) (ramp, then hold): frictionless, impermeable
// penalty contact whose extent follows the deformation, a free-draining top surface outside the
// contact, the sample bonded to an impermeable substrate, the outer rim free and drained.
// Boundaries: 0 axis, 1 rim, 2 substrate, 3 top surface.

#include "forward/Scene.h"
#include "forward/indentation/SphericalIndentation.h"

namespace jointcal
{
  struct IndentationGeometry
  {
    double sample_radius_um = 800, sample_thickness_um = 800; // ≈ 70 final contact radii (BENCHMARKS.md: sample size)
    double contact_element_um = 2.0; // element size over the contact zone (1.5 × the final contact radius)
    double grading = 1.25;           // growth of the element size away from it
  };

  class IndentationScene : public Scene<2>
  {
  public:
    static constexpr dealii::types::boundary_id axis = 0, rim = 1, substrate = 2, surface = 3;

    // contact_stiffness: the penalty ε [kPa/µm] (traction per unit penetration).
    IndentationScene(const RampHoldHistory &history, double end, std::vector<double> outputs,
                     const IndentationGeometry &geometry, double contact_stiffness);

    std::string name() const override { return "indentation"; }
    void make_mesh(dealii::Triangulation<2> &tria) const override;
    void constrain(const dealii::DoFHandler<2> &dof, double t, dealii::AffineConstraints<double> &c) const override;
    bool has_surface_response(dealii::types::boundary_id b) const override { return b == surface; }
    SurfaceResponse<2> surface_response(const dealii::Point<2> &X, const dealii::Point<2> &x, double h,
                                        double t) const override;
    double end_time() const override { return end_; }
    std::vector<double> output_times() const override;

    double depth(double t) const; // indenter depth below the undeformed surface [µm]

  private:
    RampHoldHistory history_; // times relative to contact at t = 0 (contact_time_s ignored)
    double end_;
    std::vector<double> outputs_;
    IndentationGeometry geometry_;
    double stiffness_;
  };
} // namespace jointcal
