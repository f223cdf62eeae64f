#include "inverse/HumerusDemo.h"

#include "forward/humerus/HumerusCycle.h"
#include "forward/output/FieldOutput.h"
#include "inverse/morphometrics/MorphometricsCommand.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace jointcal
{
  int run_humerus_demo(const std::string &directory)
  {
    std::filesystem::create_directories(directory);
    std::printf("\nhumerus: one flexion-extension cycle of the idealised humerus (MODEL.md scene 1, the paper's "
                "parameters, pressure-driven growth)\n");
    GrowthParameters g;
    g.law = "pressure";
    SolverParameters s;
    s.adaptive_time_step = false;
    s.reuse_factorisation = true;
    const std::string vtu = directory + "/humerus-cycle.vtu", vtk = directory + "/humerus-surface.vtk";
    const HumerusCycleResult r = run_humerus_cycle(HumerusCycleParameters{}, MaterialParameters{}, g, s,
                                                   [&](const BiphasicSolver<3> &solver) { write_vtu(solver, vtu); });
    write_surface_vtk(r.surface, vtk);
    double theta = 0;
    for (const double t : r.theta)
      theta = std::max(theta, t - 1);
    std::printf("  %u cells, %u dofs, %u steps, %u Newton iterations, %u factorisations, %.1f s\n", r.cells, r.dofs,
                r.statistics.steps, r.statistics.newton_iterations, r.statistics.factorisations, r.seconds);
    std::printf("  largest |u| %.3g um during loading, %.3g um at the end; max (theta - 1) = %.3g\n",
                r.max_load_displacement_um, r.max_displacement_um, theta);

    std::printf("  wrote %s, %s\n", vtu.c_str(), vtk.c_str());

    std::printf("\nshape metrics of the idealised humerus's reference surface (the predicted shapes of the growth fit, "
                "issue 4, are not built yet):\n");
    MorphometricsSettings metrics;
    metrics.surface = vtk;
    metrics.frame = "fe";
    metrics.output = directory + "/morphometrics.h5";
    metrics.summary = directory + "/morphometrics.json";
    metrics.figure = directory + "/morphometrics.png";
    return run_morphometrics(metrics);
  }
} // namespace jointcal
