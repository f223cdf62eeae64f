// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal tradeoff humerus`: registered under the `tradeoff` command.

#include <CLI/CLI.hpp>

namespace jointcal
{
  void add_humerus_tradeoff_command(CLI::App &tradeoff, int &status);
} // namespace jointcal
