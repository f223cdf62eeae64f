// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The outputs of a fit with free load parameters (LoadFit.h), beside the growth fit's own at the
// fitted loading: the printed comparison of the configured and the fitted loading, the HDF5 group
// /loading, and the summary's `loading` and `free_parameters`.

#include "inverse/humerus/LoadFit.h"

#include <deal.II/base/hdf5.h>

#include <nlohmann/json.hpp>

#include <cstdio>

namespace jointcal
{
  void print_load_fit(const LoadFitResult &r, const LoadFitOptions &o, const GrowthTargets &targets, std::FILE *out);
  void write_load_fit(dealii::HDF5::Group &h5, const LoadFitResult &r, const LoadFitOptions &o,
                      const GrowthTargets &targets);
  nlohmann::json load_fit_summary(const LoadFitResult &r, const LoadFitOptions &o, const GrowthTargets &targets);
  // Each free load parameter: its estimate, unit, anatomical range and 95 % profile interval.
  nlohmann::json free_load_parameters_summary(const LoadFitResult &r, const LoadFitOptions &o);
} // namespace jointcal
