// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal forward humerus`: one flexion–extension cycle of the humerus (docs/model.md, Scene: humerus
// flexion–extension cycle) on the real mesh or the idealised one, with its HDF5 result, VTU and
// published-layout surface VTK.

#include <CLI/CLI.hpp>

namespace jointcal
{
  void add_forward_humerus_command(CLI::App &forward, int &status);
} // namespace jointcal
