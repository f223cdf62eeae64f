#include "inverse/cli/HumerusDemo.h"

#include "inverse/cli/FitGrowthCommand.h"

#include <cstdio>
#include <filesystem>

namespace jointcal
{
  int run_humerus_demo(const std::string &directory)
  {
    std::filesystem::create_directories(directory);
    std::printf("\nhumerus: the growth fit on the idealised humerus (MODEL.md scene 1, the paper's parameters, "
                "pressure-driven growth): three flexion-extension cycles give the growth response, then NLopt "
                "searches (k_b, k_m) against the measured group means embedded from configs/growth-targets.csv\n");
    FitGrowthSettings s;
    s.output = directory + "/growth-fit.h5";
    s.summary = directory + "/growth-fit.json";
    s.figure = directory + "/growth-fit.png";
    return run_fit_growth(s);
  }
} // namespace jointcal
