// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal tradeoff SCENE`: the speed/accuracy study of a scene's fidelity levels, as a table, an
// HDF5 result, a JSON summary and a figure.

#include <CLI/CLI.hpp>

namespace jointcal
{
  void add_tradeoff_command(CLI::App &app, int &status);
} // namespace jointcal
