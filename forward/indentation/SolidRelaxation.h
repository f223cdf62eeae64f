// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The solid of the closed-form indentation models (docs/model.md (M48)–(M50)): poroelastic (an
// elastic solid that drains), viscoelastic (a solid that relaxes, no fluid) or poroviscoelastic
// (both, in the separable approximation). The viscous relaxation is a Prony series over the
// equilibrium shear modulus μ, G(t) = μ [1 + Σ_i w_i e^(−t/τ_i)] (M48), so that μ keeps its meaning
// (the relaxed, drained modulus) in every model and w_i ≥ 0 is the only constraint on a term.

#include "forward/Words.h"
#include "forward/io/InputError.h"

#include <cmath>
#include <string>
#include <vector>

namespace jointcal
{
  enum class SolidModel
  {
    poroelastic,
    viscoelastic,
    poroviscoelastic
  };
  inline const Words<SolidModel> &solid_models()
  {
    static const Words<SolidModel> words{{"poroelastic", SolidModel::poroelastic},
                                         {"viscoelastic", SolidModel::viscoelastic},
                                         {"poroviscoelastic", SolidModel::poroviscoelastic}};
    return words;
  }
  inline bool drains(SolidModel s) { return s != SolidModel::viscoelastic; }
  inline bool relaxes(SolidModel s) { return s != SolidModel::poroelastic; }

  constexpr unsigned int max_prony_terms = 3;

  // G(t)/μ = 1 + Σ_i w_i e^(−t/τ_i) (M48); no terms: an elastic solid.
  struct PronySeries
  {
    std::vector<double> weight, tau_s; // w_i [-] ≥ 0, τ_i [s] > 0

    unsigned int terms() const { return unsigned(weight.size()); }
    double relaxation(double t) const // G(t)/μ
    {
      double g = 1;
      for (unsigned int i = 0; i < terms(); ++i)
        g += weight[i] * std::exp(-t / tau_s[i]);
      return g;
    }
    double instantaneous() const { return relaxation(0); } // G0/μ
    void validate() const // throws InputError naming the term
    {
      if (weight.size() != tau_s.size() || terms() > max_prony_terms)
        throw InputError("Prony series: give as many weights as times, at most " + std::to_string(max_prony_terms));
      for (unsigned int i = 0; i < terms(); ++i)
        if (!(weight[i] >= 0 && std::isfinite(weight[i])) || !(tau_s[i] > 0 && std::isfinite(tau_s[i])))
          throw InputError("Prony term " + std::to_string(i + 1) + ": the weight must be >= 0 and the time [s] > 0");
    }
  };
} // namespace jointcal
