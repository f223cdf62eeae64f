// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// One-dimensional consolidation problems on a laterally confined column (docs/model.md,
// Exact solutions and convergence orders): height L along z,
// the loaded face z = 0 drained and moving, the face z = L fixed and impermeable, lateral faces
// confined (zero normal displacement) and impermeable.

#include "forward/Scene.h"

namespace jointcal
{
  class ConfinedColumn : public Scene<3>
  {
  public:
    static constexpr dealii::types::boundary_id loaded_face = 4, fixed_face = 5;

    ConfinedColumn(double height, unsigned int elements) : L(height), n(elements) {}
    void make_mesh(dealii::Triangulation<3> &tria) const override;
    void constrain(const dealii::DoFHandler<3> &dof, double t, dealii::AffineConstraints<double> &c) const override;

    const double L;
    const unsigned int n;

  protected:
    // Additional conditions on the loaded face at time t (a prescribed displacement, or none).
    virtual void constrain_loaded_face(const dealii::DoFHandler<3> &, double, dealii::AffineConstraints<double> &) const {}
  };

  // Terzaghi creep: a step traction σ0 [kPa] on the drained face, held until end_time.
  class TerzaghiScene : public ConfinedColumn
  {
  public:
    TerzaghiScene(double height, unsigned int elements, double sigma0, double end, std::vector<double> outputs)
      : ConfinedColumn(height, elements), sigma0(sigma0), end_(end), outputs_(std::move(outputs)) {}
    std::string name() const override { return "terzaghi"; }
    bool is_loaded(dealii::types::boundary_id b) const override { return b == loaded_face; }
    dealii::Tensor<1, 3> traction(const dealii::Point<3> &, const dealii::Tensor<1, 3> &N, dealii::types::boundary_id,
                                  double) const override
    {
      return -sigma0 * N;
    }
    double end_time() const override { return end_; }
    std::vector<double> output_times() const override { return outputs_; }

    const double sigma0;

  private:
    double end_;
    std::vector<double> outputs_;
  };

  // Confined compression, displacement ramp at V0 [µm/s] up to t0 [s], then hold.
  class RampHoldScene : public ConfinedColumn
  {
  public:
    RampHoldScene(double height, unsigned int elements, double V0, double t0, double end, std::vector<double> outputs)
      : ConfinedColumn(height, elements), V0(V0), t0(t0), end_(end), outputs_(std::move(outputs)) {}
    std::string name() const override { return "mow"; }
    double end_time() const override { return end_; }
    std::vector<double> output_times() const override;

    const double V0, t0;

  protected:
    void constrain_loaded_face(const dealii::DoFHandler<3> &dof, double t,
                               dealii::AffineConstraints<double> &c) const override;

  private:
    double end_;
    std::vector<double> outputs_;
  };
} // namespace jointcal
