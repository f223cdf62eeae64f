// The jointcal command line: one executable, one subcommand per task (DESIGN.md).
#include "forward/ParameterFile.h"
#include "forward/verification/Verification.h"
#include "inverse/HumerusDemo.h"
#include "inverse/IndentationDemo.h"
#include "inverse/indentation/FitPermeabilityCommand.h"
#include "inverse/humerus/FitGrowthCommand.h"
#include "inverse/humerus/ForwardHumerusCommand.h"
#include "inverse/indentation/ForwardIndentationCommand.h"
#include "inverse/morphometrics/MorphometricsCommand.h"
#include "inverse/report/ReportCommand.h"
#include "inverse/statistics/StatsCommand.h"
#include "inverse/tradeoff/TradeoffCommand.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/revision.h>

#include <CLI/CLI.hpp>
#include <ceres/version.h>
#include <nlopt.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace
{
  using namespace jointcal;

  void print_report(const VerificationReport &r)
  {
    std::printf("%s: %s\n", r.scene.c_str(), r.description.c_str());
    for (const auto &c : r.checks)
      std::printf("  %-58s %11.3e  (tolerance %8.1e)  %s\n", c.quantity.c_str(), c.error, c.tolerance,
                  c.passed() ? "ok" : "FAILED");
    std::printf("  %u dofs, %u steps, %u Newton iterations, %u factorisations, %u cut-backs, %.2f s (assembly %.2f s, factorisation %.2f s, solves %.2f s)\n",
                unsigned(r.dofs), r.statistics.steps, r.statistics.newton_iterations, r.statistics.factorisations,
                r.statistics.cutbacks, r.seconds, r.statistics.assembly_seconds, r.statistics.factorisation_seconds, r.statistics.solve_seconds);
  }

  int run_verifications(const std::vector<std::string> &names, const VerificationOptions &options)
  {
    bool ok = true;
    for (const auto &name : names)
      {
        const VerificationReport r = verify(name, options);
        print_report(r);
        ok = ok && r.passed();
      }
    return ok ? 0 : 1;
  }

  // A subcommand whose capability is not built yet says so and fails, rather than pretending.
  void not_yet(CLI::App &app, const std::string &name, const std::string &what)
  {
    auto *cmd = app.add_subcommand(name, what + " (not available in this version)");
    cmd->allow_extras();
    cmd->callback([name]() {
      std::cerr << "jointcal " << name << ": not available in this version of jointcal\n";
      std::exit(2);
    });
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  CLI::App app{"jointcal: calibration and inverse analysis for joint-morphogenesis models (units: um, s, kPa)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("jointcal 0.1 (deal.II ") + DEAL_II_PACKAGE_VERSION + ", Ceres " +
                                       CERES_VERSION_STRING + ", NLopt " + std::to_string(nlopt::version_major()) +
                                       "." + std::to_string(nlopt::version_minor()) + ")");

  int status = 0;
  VerificationOptions options;

  auto *demo = app.add_subcommand("demo", "the main job on the embedded defaults: every verification scene "
                                          "against its exact solution, an indentation curve fitted by Ceres, a "
                                          "humerus growth cycle and shape metrics");
  std::string demo_directory = "jointcal-demo";
  demo->add_option("--output", demo_directory, "directory of the demo's files (default jointcal-demo)");
  demo->callback([&]() {
    status = run_verifications(verification_names(), options);
    status = std::max(status, run_indentation_demo(demo_directory));
    status = std::max(status, run_humerus_demo(demo_directory));
    const std::string &d = demo_directory;
    if (write_report_index(d + "/index.html", {d + "/gel-export.h5", d + "/permeability-fit.h5", d + "/growth-fit.h5"}) != 0)
      status = std::max(status, 1);
    std::printf("\ndemo files (result, summary, figure, report) in %s/; their reports: %s/index.html\n",
                demo_directory.c_str(), demo_directory.c_str());
  });

  auto *forward = app.add_subcommand("forward", "one forward run");
  forward->require_subcommand(1);
  auto *verify_cmd = forward->add_subcommand("verify", "a verification scene against its exact solution");
  std::string name;
  verify_cmd->add_option("NAME", name, "terzaghi | mow | mandel | free-growth | confined-growth | unconfined | all")->required();
  verify_cmd->add_option("--refine", options.refinement, "mesh refinement factor (elements x N)")->check(CLI::PositiveNumber);
  verify_cmd->add_option("--dt-factor", options.time_step_factor, "time step x F")->check(CLI::PositiveNumber);
  verify_cmd->add_option("--output", options.output_directory,
                         "directory for NAME.h5 (every output time) and NAME-NNNN.vtu (ParaView)")->check(CLI::ExistingDirectory);
  verify_cmd->callback([&]() {
    status = run_verifications(name == "all" ? verification_names() : std::vector<std::string>{name}, options);
  });
  add_forward_indentation_command(*forward, status);
  add_forward_humerus_command(*forward, status);

  add_fit_permeability_command(app, status);
  add_fit_growth_command(app, status);
  not_yet(app, "sensitivity", "sensitivity and identifiability analysis");
  add_morphometrics_command(app, status);
  add_stats_command(app, status);
  add_tradeoff_command(app, status);
  add_report_command(app, status);

  try
    {
      app.parse(argc, argv);
    }
  catch (const CLI::ParseError &e)
    {
      return app.exit(e);
    }
  catch (const InputError &e)
    {
      std::cerr << "jointcal: " << e.what() << '\n';
      return 2;
    }
  catch (const std::exception &e)
    {
      std::cerr << "jointcal: " << e.what() << '\n';
      return 1;
    }
  return status;
}
