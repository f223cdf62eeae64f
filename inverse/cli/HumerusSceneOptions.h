// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The command-line options of the humerus scene that every humerus command shares: mesh, grid
// scale, drainage, supports and time step.

#include "forward/humerus/HumerusCycleScene.h"

#include <CLI/CLI.hpp>

namespace jointcal
{
  void add_humerus_scene_options(CLI::App &cmd, HumerusCycleParameters &scene);
} // namespace jointcal
