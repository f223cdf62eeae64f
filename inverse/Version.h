// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The program's version with those of the libraries it is built on, as results record it.

#include <deal.II/base/revision.h>

#include <ceres/version.h>
#include <nlopt.hpp>

#include <string>

namespace jointcal
{
  inline std::string version_string()
  {
    return std::string("jointcal 0.1 (deal.II ") + DEAL_II_PACKAGE_VERSION + ", Ceres " + CERES_VERSION_STRING +
           ", NLopt " + std::to_string(nlopt::version_major()) + "." + std::to_string(nlopt::version_minor()) + ")";
  }
} // namespace jointcal
