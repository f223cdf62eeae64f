#include "inverse/IndentationDemo.h"

#include "forward/ParameterFile.h"
#include "inverse/indentation/FitPermeabilityCommand.h"
#include "inverse/indentation/ForwardIndentationCommand.h"

#include <cstdio>
#include <filesystem>

namespace jointcal
{
  int run_indentation_demo(const std::string &directory)
  {
    std::filesystem::create_directories(directory);
    const std::string config = std::string(JOINTCAL_SOURCE_DIR) + "/configs/gel.prm";

    ForwardIndentationSettings curve;
    curve.csv = directory + "/gel-closed-form.csv";
    curve.material = MaterialParameters::from_file(config); // the curve is made at the gel's own parameters
    std::printf("\nindentation: a gel-like curve (K0 = 1e-3 um^2, mu = lambda = 100 kPa) from the closed-form model, "
                "0.2 %% noise, fitted back\n");
    run_forward_indentation(curve, "jointcal forward indentation --model closed-form --K0 1e-3 --mu 100 --lambda 100 --csv " +
                                     curve.csv);

    FitPermeabilitySettings fit;
    fit.files = {curve.csv};
    fit.config = config;
    fit.output = directory + "/permeability-fit.h5";
    fit.summary = directory + "/permeability-fit.json";
    fit.figure = directory + "/permeability-fit.png";
    fit.quiet = true;
    return run_fit_permeability(fit, "jointcal fit-permeability " + curve.csv + " --config " + config);
  }
} // namespace jointcal
