#include "inverse/cli/HumerusSceneOptions.h"
#include "inverse/cli/OptionChecks.h"

#include <map>

namespace jointcal
{
  void add_humerus_scene_options(CLI::App &cmd, HumerusCycleParameters &scene)
  {
    cmd.add_option("--mesh", scene.mesh, "Abaqus .inp mesh in um (default: the idealised humerus), e.g. "
                                         "../shared/data/humerus/humerus_mesh_17dpa_coarse.inp")
      ->check(CLI::ExistingFile);
    cmd.add_option("--grid-scale", scene.grid_scale, "mesh coordinates x this (default 2.5)")->check(checks::positive());
    cmd.add_option("--drainage", scene.drainage, "faces with p = 0: 'shaft and head' (default) | everywhere | bottom");
    std::map<std::string, HumerusSupports> supports;
    for (const HumerusSupports s : {HumerusSupports::averaged, HumerusSupports::pinned})
      supports[to_string(s)] = s; // the names the results record
    cmd.add_option("--supports", scene.supports,
                   "in-plane supports of the bottom face: averaged (default; rigid motions removed on average) | "
                   "pinned (two vertices; the lateral load through one vertex)")
      ->transform(CLI::CheckedTransformer(supports));
    cmd.add_option("--time-step", scene.time_step_s, "time step of the cycles [s] (default 0.01)")
      ->check(checks::positive());
  }
} // namespace jointcal
