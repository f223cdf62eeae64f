// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Anderson acceleration (type II) of the modified-Newton iteration x ← x + f, f = −M⁻¹R(x), with
// M the stale factorised Jacobian: the step mixes the last few steps so that their residual
// changes cancel the current residual in the least-squares sense,
//   γ = argmin ‖W (R_k − ΔR γ)‖,   s_k = f_k − (ΔX + ΔF) γ,
// (Walker & Ni 2011, SIAM J. Numer. Anal. 49:1715). W weighs each block by the scale its
// convergence is judged on. The differences hold for one residual function while M stays the
// same: reset on a new factorisation and at each time step (differences kept from the last step
// mislead more often than they help).

#include <deal.II/lac/vector.h>

#include <deque>

namespace jointcal
{
  class AndersonMixing
  {
  public:
    explicit AndersonMixing(unsigned int depth) : depth_(depth) {}

    void reset();
    // weighted_residual = W R(x_k), step = f_k on entry; the mixed step s_k on return.
    void mix(const dealii::Vector<double> &weighted_residual, dealii::Vector<double> &step);
    // The move x_{k+1} − x_k actually taken after the last mix (any step length).
    void moved(const dealii::Vector<double> &change);
    unsigned int size() const { return static_cast<unsigned int>(history_.size()); }

  private:
    struct Difference
    {
      dealii::Vector<double> residual, step, move; // ΔWR, ΔF, ΔX of one iteration
    };
    unsigned int depth_;
    std::deque<Difference> history_;
    dealii::Vector<double> last_residual_, last_step_, last_move_;
    bool have_last_ = false, have_move_ = false;
  };
} // namespace jointcal
