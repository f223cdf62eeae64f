// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/indentation/CorrelatedNoise.h"

#include <algorithm>
#include <cmath>

namespace jointcal
{
  double Ar1Noise::variance_factor() const { return rho > 0 ? (1 + rho) / (1 - rho) : 1.0; }

  Ar1Noise ar1_noise(const std::vector<std::vector<double>> &residuals)
  {
    Ar1Noise n;
    double lagged = 0, previous = 0; // Σ e_t e_{t−1}, Σ e_{t−1}²
    for (const auto &e : residuals)
      for (std::size_t t = 1; t < e.size(); ++t)
        lagged += e[t] * e[t - 1], previous += e[t - 1] * e[t - 1];
    n.rho = previous > 0 ? std::clamp(lagged / previous, -0.999999, 0.999999) : 0.0;
    // (M51): −2 ln L = Σ_curves [n ln(2π σ_u²) − ln(1 − ρ²)] + (Σ u_t² + (1 − ρ²) e_0²)/σ_u²,
    // with σ_u² at its maximum-likelihood value for this ρ.
    double squares = 0, first_terms = 0;
    for (const auto &e : residuals)
      {
        if (e.empty())
          continue;
        squares += (1 - n.rho * n.rho) * e[0] * e[0];
        for (std::size_t t = 1; t < e.size(); ++t)
          squares += (e[t] - n.rho * e[t - 1]) * (e[t] - n.rho * e[t - 1]);
        n.samples += unsigned(e.size());
        first_terms += 1;
      }
    const double variance = n.samples > 0 ? std::max(squares / n.samples, 1e-300) : 1.0;
    n.innovation_sd = std::sqrt(variance);
    n.log_likelihood = -0.5 * n.samples * (std::log(2 * M_PI * variance) + 1) + 0.5 * first_terms * std::log(1 - n.rho * n.rho);
    return n;
  }

  ModelEvidence model_evidence(const std::string &model, const unsigned int parameters, const double rms,
                               const Ar1Noise &noise)
  {
    ModelEvidence m{model, parameters, rms, noise};
    const double n = m.noise.samples, k = parameters + 2.0; // + ρ and σ_u
    m.aic = -2 * m.noise.log_likelihood + 2 * k;
    m.bic = -2 * m.noise.log_likelihood + k * std::log(n);
    const double independent = -0.5 * n * (std::log(2 * M_PI * rms * rms) + 1); // ρ = 0, σ = RMS
    m.independent_aic = -2 * independent + 2 * (parameters + 1.0);
    return m;
  }

  std::size_t choose_model(std::vector<ModelEvidence> &models)
  {
    std::size_t best = 0;
    for (std::size_t i = 1; i < models.size(); ++i)
      if (models[i].bic < models[best].bic)
        best = i;
    std::size_t chosen = best;
    for (std::size_t i = 0; i < models.size(); ++i)
      if (models[i].bic <= models[best].bic + 2 && models[i].parameters < models[chosen].parameters)
        chosen = i;
    for (std::size_t i = 0; i < models.size(); ++i)
      models[i].preferred = i == chosen;
    return chosen;
  }
} // namespace jointcal
