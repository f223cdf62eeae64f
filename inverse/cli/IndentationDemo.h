// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The indentation part of `jointcal demo`: a gel-like curve from the closed-form model with
// instrument noise, fitted back by Ceres, with its report, result file, summary and figure.

#include <string>

namespace jointcal
{
  int run_indentation_demo(const std::string &directory);
} // namespace jointcal
