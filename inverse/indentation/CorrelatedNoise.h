// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The residuals of a curve fit as first-order autoregressive noise, e_t = ρ e_{t−1} + u_t with
// u_t ~ N(0, σ_u²) (docs/model.md (M51)): what a model that misses a curve's shape leaves, and what
// the comparison of models and their intervals must admit. Independent noise is the case ρ = 0.

#include <cmath>
#include <string>
#include <vector>

namespace jointcal
{
  struct Ar1Noise
  {
    double rho = 0;            // lag-1 autocorrelation, pooled over the curves
    double innovation_sd = 0;  // σ_u [fraction of the peak force]
    double log_likelihood = 0; // exact Gaussian AR(1) log-likelihood of the residuals at (ρ, σ_u)
    unsigned int samples = 0;
    // The factor by which the variance of a slowly varying estimate grows under this noise:
    // (1 + ρ)/(1 − ρ), 1 for ρ ≤ 0 (M52).
    double variance_factor() const;
    double effective_samples() const { return samples / variance_factor(); }
  };

  // residuals: one vector per curve, in time order.
  Ar1Noise ar1_noise(const std::vector<std::vector<double>> &residuals);

  // One model fitted to the curves, as the comparison sees it.
  struct ModelEvidence
  {
    std::string model;          // "poroelastic", "poroviscoelastic (2 Prony terms)", ...
    unsigned int parameters = 0; // free parameters, peak factors included
    double rms = 0;             // [fraction of the peak force]
    Ar1Noise noise;
    double aic = 0, bic = 0;    // from the AR(1) likelihood, ρ and σ_u counted as parameters
    double independent_aic = 0; // from an independent-noise likelihood, for contrast
    double K0 = NAN, K0_lower = NAN, K0_upper = NAN; // the model's permeability estimate [µm²] (NaN: none)
    bool preferred = false;
  };

  // noise: the model's residuals as AR(1) noise (ar1_noise).
  ModelEvidence model_evidence(const std::string &model, unsigned int parameters, double rms, const Ar1Noise &noise);

  // Marks the model of smallest AR(1) BIC preferred; among models within 2 of it, the one of
  // fewest parameters (the data do not tell them apart, so the simpler stands). Returns its index.
  std::size_t choose_model(std::vector<ModelEvidence> &models);
} // namespace jointcal
