// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/AndersonMixing.h"

#include <cmath>
#include <vector>

namespace jointcal
{
  using dealii::Vector;

  void AndersonMixing::reset()
  {
    history_.clear();
    have_last_ = have_move_ = false;
  }

  void AndersonMixing::moved(const Vector<double> &change)
  {
    last_move_ = change;
    have_move_ = true;
  }

  void AndersonMixing::mix(const Vector<double> &weighted_residual, Vector<double> &step)
  {
    if (have_last_ && have_move_)
      {
        Difference d{weighted_residual, step, last_move_};
        d.residual -= last_residual_;
        d.step -= last_step_;
        history_.push_back(std::move(d));
        if (history_.size() > depth_)
          history_.pop_front();
      }
    last_residual_ = weighted_residual;
    last_step_ = step;
    have_last_ = true;
    have_move_ = false;
    if (history_.empty())
      return;

    // γ by modified Gram–Schmidt QR of the columns ΔWR; a column (nearly) dependent on the
    // others is left out.
    const std::size_t m = history_.size();
    std::vector<Vector<double>> q;
    std::vector<std::size_t> column;
    std::vector<std::vector<double>> r; // r[k][l]: R entry of column l (l ≥ k) in row k
    for (std::size_t j = 0; j < m; ++j)
      {
        Vector<double> v = history_[j].residual;
        const double norm = v.l2_norm();
        std::vector<double> coefficients;
        for (const auto &qk : q)
          {
            const double c = qk * v;
            v.add(-c, qk);
            coefficients.push_back(c);
          }
        const double rest = v.l2_norm();
        if (!(rest > 1e-10 * norm))
          continue;
        v /= rest;
        coefficients.push_back(rest);
        q.push_back(std::move(v));
        column.push_back(j);
        r.push_back(std::move(coefficients)); // column of R: rows 0..k
      }
    const std::size_t k = q.size();
    std::vector<double> gamma(k, 0.0), rhs(k);
    for (std::size_t i = 0; i < k; ++i)
      rhs[i] = q[i] * weighted_residual;
    for (std::size_t i = k; i-- > 0;) // back substitution: R γ = Qᵀ W R_k (r[l][i]: row i of column l)
      {
        double v = rhs[i];
        for (std::size_t l = i + 1; l < k; ++l)
          v -= r[l][i] * gamma[l];
        gamma[i] = v / r[i][i];
      }
    for (std::size_t i = 0; i < k; ++i)
      {
        const Difference &d = history_[column[i]];
        step.add(-gamma[i], d.move);
        step.add(-gamma[i], d.step);
      }
  }
} // namespace jointcal
