// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/HumerusSceneOptions.h"
#include "inverse/cli/OptionChecks.h"

namespace jointcal
{
  void add_humerus_scene_options(CLI::App &cmd, HumerusCycleParameters &scene)
  {
    cmd.add_option("--mesh", scene.mesh, "Abaqus .inp mesh in um (default: the idealised humerus), e.g. "
                                         "data/humerus/humerus_mesh_17dpa_coarse.inp")
      ->check(CLI::ExistingFile);
    cmd.add_option("--grid-scale", scene.grid_scale, "mesh coordinates x this (default 2.5)")->check(checks::positive());
    add_choice(cmd, "--drainage", scene.drainage, humerus_drainages(),
               "faces with p = 0: 'shaft and head' (default) | everywhere | bottom");
    add_choice(cmd, "--supports", scene.supports, humerus_supports(),
               "in-plane supports of the bottom face: averaged (default; rigid motions removed on average) | "
               "pinned (two vertices; the lateral load through one vertex)");
    cmd.add_option("--time-step", scene.time_step_s, "time step of the cycles [s] (default 0.01)")
      ->check(checks::positive());
  }
} // namespace jointcal
