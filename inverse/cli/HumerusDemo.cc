// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/HumerusDemo.h"

#include "inverse/Resources.h"
#include "inverse/cli/CompareCommand.h"
#include "inverse/cli/FitGrowthCommand.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace jointcal
{
  int run_humerus_demo(const std::string &directory, std::vector<std::string> &results)
  {
    std::filesystem::create_directories(directory);
    FitGrowthSettings s;
    s.scene.mesh = resource("data/humerus/humerus_mesh_17dpa_coarse.inp");
    s.scene.time_step_s = 0.05;                         // coarse cycles (21 steps): see the printout
    s.fit.map_points = 0, s.fit.profile_points = 9;     // the estimates and their intervals; no chi2 map
    s.output = directory + "/growth-fit.h5";
    s.summary = directory + "/growth-fit.json";
    s.figure = directory + "/growth-fit.png";
    s.quiet = true;
    std::printf("\nhumerus: the growth fit on the real 17-dpa coarse mesh (%s; docs/model.md, Scene: humerus "
                "flexion-extension cycle; the paper's parameters, pressure-driven growth, level a) against the "
                "measured group means embedded from configs/growth-targets.csv. Its three response cycles take "
                "21 steps of 0.05 s, coarse in time to keep the demo short: fit-growth at the default 0.01 s is "
                "the faithful run\n",
                s.scene.mesh.c_str());
    int status = run_fit_growth(s);
    results.push_back(s.output);

    CompareSettings c;
    c.fit = s;
    // The ranking and the nested test need only the minima. The profile intervals of each hypothesis
    // (compare's default) would take 4 minutes more here: alpha's fit draws two shapes per evaluation.
    c.fit.fit.profile_points = 0;
    c.hypotheses = resource("configs/hypotheses/demo.hypotheses");
    c.journal = growth_fit_journal(s); // the fit's cycles and evaluations: only alpha's search is new
    c.output = directory + "/compare.h5";
    c.summary = directory + "/compare.json";
    c.figure = directory + "/compare.png";
    std::printf("\ncompare: the paper's law against the same law with the GSK101 group keeping a share alpha of the "
                "mechanosensitivity (%s), on the same data, ranked by their minima (no profiles: `compare` "
                "gives them by default); the cycles and the paper's evaluations are read back from the fit's "
                "journal\n",
                c.hypotheses.c_str());
    status = std::max(status, run_compare(c));
    results.push_back(c.output);
    return status;
  }
} // namespace jointcal
