// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/IndentationDemo.h"

#include "forward/ParameterFile.h"
#include "inverse/Resources.h"
#include "inverse/cli/FitPermeabilityCommand.h"
#include "inverse/cli/ForwardIndentationCommand.h"

#include <cstdio>
#include <filesystem>

namespace jointcal
{
  int run_indentation_demo(const std::string &directory)
  {
    std::filesystem::create_directories(directory);
    const std::string config = resource("configs/gel.prm");

    // The curve as an instrument exports it: a TriboScan text export with an approach from a
    // negative depth, an unloading, a force baseline and the depth's zero 0.1 um off contact.
    ForwardIndentationSettings curve;
    curve.csv = directory + "/gel-export.txt";
    curve.format = CurveFormat::triboscan;
    curve.result = directory + "/gel-export.h5";
    curve.material = MaterialParameters::from_file(config); // the curve is made at the gel's own parameters
    curve.sampling.approach_s = 3, curve.sampling.approach_start_depth_um = -0.3, curve.sampling.unload_s = 10;
    curve.sampling.depth_offset_um = 0.1;
    curve.baseline_uN = 0.5;
    std::printf("\nindentation: a gel-like curve (K0 = 1e-3 um^2, mu = lambda = 100 kPa) from the closed-form model, "
                "0.2 %% noise, exported as an instrument would (approach, unloading, 0.5 uN baseline, depth zero "
                "0.1 um off contact), fitted back\n");
    run_forward_indentation(curve);

    FitPermeabilitySettings fit;
    fit.files = {curve.csv};
    fit.config = config;
    fit.output = directory + "/permeability-fit.h5";
    fit.summary = directory + "/permeability-fit.json";
    fit.figure = directory + "/permeability-fit.png";
    fit.quiet = true;
    return run_fit_permeability(fit);
  }
} // namespace jointcal
