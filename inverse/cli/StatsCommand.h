// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal stats CSV`: group statistics of measured morphometrics, per limb and per animal.

#include <CLI/CLI.hpp>

namespace jointcal
{
  void add_stats_command(CLI::App &app, int &status);
} // namespace jointcal
