// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Variance-based indices from a Saltelli design (Saltelli et al. 2010): two N × p matrices A and B
// from a 2p-dimensional Sobol' low-discrepancy sequence, and for each parameter i the matrix AB_i
// (A with column i from B); N (p + 2) evaluations in the order A, B, AB_1, …, AB_p.
//   first order (Saltelli 2010):  S_i  = mean(f_B (f_ABi − f_A)) / V
//   total (Jansen 1999):          ST_i = mean((f_A − f_ABi)²) / (2V)
// V is the variance of f over A and B. For an observable of several columns (a curve) the
// numerators and V are summed over its columns (the variance-weighted, integrated index).
// 95 % intervals: percentile bootstrap over the N rows.

#include "inverse/sensitivity/IndexEstimate.h"

#include <cstdint>

namespace jointcal
{
  // The unit-cube points of the design (the sequence's first point, at the origin, is skipped).
  std::vector<std::vector<double>> saltelli_points(unsigned int parameters, std::size_t base_samples);

  // Indices "first_order" and "total" for each observable, from the first `rows` of the N base rows
  // (rows < N gives the estimate of a smaller design: the convergence check).
  std::vector<ParameterIndices> sobol_indices(const DesignOutputs &d, unsigned int parameters, std::size_t base_samples,
                                              std::size_t rows, const std::vector<ReportedObservable> &observables,
                                              unsigned int bootstrap, std::uint64_t seed);
} // namespace jointcal
