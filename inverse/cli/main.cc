// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The jointcal command line: one executable, one subcommand per task (docs/design.md, Command line).
#include "forward/ParameterFile.h"
#include "forward/verification/Verification.h"
#include "inverse/cli/HumerusDemo.h"
#include "inverse/EvaluationPool.h"
#include "inverse/cli/IndentationDemo.h"
#include "inverse/cli/SensitivityDemo.h"
#include "inverse/cli/FitPermeabilityCommand.h"
#include "inverse/cli/CompareCommand.h"
#include "inverse/cli/FitGrowthCommand.h"
#include "inverse/cli/ForwardHumerusCommand.h"
#include "inverse/cli/ForwardIndentationCommand.h"
#include "inverse/cli/MorphometricsCommand.h"
#include "inverse/cli/ReportCommand.h"
#include "inverse/cli/SensitivityCommand.h"
#include "inverse/Version.h"
#include "inverse/cli/StatsCommand.h"
#include "inverse/cli/TradeoffCommand.h"
#include "inverse/cli/OptionChecks.h"
#include "inverse/Resources.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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

  // The commands that spread their evaluations over MPI ranks (fit-permeability with --each, its
  // curves); any other runs on one.
  const std::vector<std::string> distributed_commands = {"sensitivity", "fit-growth", "compare", "tradeoff",
                                                         "fit-permeability --each"};

  bool distributes_over_ranks(int argc, char **argv)
  {
    if (argc < 2)
      return false;
    const std::string command = argv[1];
    const bool each = command == "fit-permeability" &&
                      std::any_of(argv + 2, argv + argc, [](const char *a) { return std::string(a) == "--each"; });
    return each || std::find(distributed_commands.begin(), distributed_commands.end(), command) != distributed_commands.end();
  }

  // "`a`, `b` and `c`": the distributed commands, as the refusal of a one-rank command names them.
  std::string distributed_command_list()
  {
    std::string list;
    for (std::size_t i = 0; i < distributed_commands.size(); ++i)
      list += (i == 0 ? "" : i + 1 == distributed_commands.size() ? " and " : ", ") + ("`" + distributed_commands[i] + "`");
    return list;
  }

  // `demo`: every verification scene, then the indentation, humerus and sensitivity demos, and the
  // index page of their reports.
  void add_demo_command(CLI::App &app, int &status)
  {
    auto directory = std::make_shared<std::string>("jointcal-demo");
    auto *demo = app.add_subcommand("demo", "the main job on the bundled data: every verification scene against "
                                            "its exact solution, an instrument export fitted by Ceres, the growth "
                                            "fit on the real coarse humerus against the measured means, a "
                                            "comparison of two growth hypotheses, a sensitivity analysis, and "
                                            "their reports");
    demo->add_option("--output", *directory, "directory of the demo's files (default jointcal-demo)");
    demo->callback([directory, &status]() {
      const std::string &d = *directory;
      status = run_verifications(verification_names(), VerificationOptions());
      status = std::max(status, run_indentation_demo(d));
      std::vector<std::string> results = {d + "/gel-export.h5", d + "/permeability-fit.h5"};
      status = std::max(status, run_humerus_demo(d, results));
      status = std::max(status, run_sensitivity_demo(d, results));
      if (write_report_index(d + "/index.html", results) != 0)
        status = std::max(status, 1);
      std::printf("\ndemo files (result, summary, figure, report) in %s/; their reports: %s/index.html\n", d.c_str(),
                  d.c_str());
    });
  }

  // `forward verify NAME`: a verification scene against its exact solution.
  void add_verify_command(CLI::App &forward, int &status)
  {
    struct Settings
    {
      std::string name;
      VerificationOptions options;
    };
    auto s = std::make_shared<Settings>();
    auto *cmd = forward.add_subcommand("verify", "a verification scene against its exact solution");
    cmd->add_option("NAME", s->name, "terzaghi | mow | mandel | free-growth | confined-growth | unconfined | all")->required();
    cmd->add_option("--refine", s->options.refinement, "mesh refinement factor (elements x N)")->check(checks::positive());
    cmd->add_option("--dt-factor", s->options.time_step_factor, "time step x F")->check(checks::positive());
    cmd->add_option("--output", s->options.output_directory,
                    "directory for NAME.h5 (every output time) and NAME-NNNN.vtu (ParaView)")->check(CLI::ExistingDirectory);
    cmd->callback([s, &status]() {
      status = run_verifications(s->name == "all" ? verification_names() : std::vector<std::string>{s->name}, s->options);
    });
  }

  // Started by mpirun or mpiexec (Open MPI, or a PMI launcher such as MPICH's).
  bool under_mpi_launcher()
  {
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  }
} // namespace

int main(int argc, char **argv)
{
  // MPI is started only for the commands that spread over ranks and the demo (it runs a growth
  // fit and a sensitivity), or to refuse a one-rank command under a launcher: starting it takes
  // longer than a closed-form permeability fit (BENCHMARKS.md). Without it, mpi_rank() is 0 and
  // mpi_ranks() 1 (EvaluationPool.h).
  const bool distributed = distributes_over_ranks(argc, argv);
  std::optional<dealii::Utilities::MPI::MPI_InitFinalize> mpi;
  if (distributed || (argc > 1 && std::string(argv[1]) == "demo") || under_mpi_launcher())
    mpi.emplace(argc, argv, dealii::numbers::invalid_unsigned_int);
  CLI::App app{"jointcal: calibration and inverse analysis for joint-morphogenesis models (units: um, s, kPa)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    return version_string() + "\nreports and configurations: " + resource_directory().path + " (" +
           resource_directory().source + ")";
  });

  // The commands that spread their evaluations run one thread per rank, so that their results do
  // not depend on the number of ranks (threads change the order of deal.II's parallel sums; the
  // humerus cycle gains nothing from a second thread: BENCHMARKS.md).
  if (distributed)
    dealii::MultithreadInfo::set_thread_limit(1);
  // Under mpirun every rank runs the command; rank 0 alone prints and writes.
  const unsigned int ranks = mpi_ranks();
  if (ranks > 1)
    {
      if (!distributed)
        {
          if (mpi_rank() == 0)
            std::cerr << "jointcal " << (argc < 2 ? "" : argv[1])
                      << ": runs on one rank; under mpirun only " << distributed_command_list()
                      << " spread their evaluations\n";
          return 2;
        }
      if (mpi_rank() != 0)
        {
          if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))
            return 1;
        }
    }

  int status = 0;
  add_demo_command(app, status);
  auto *forward = app.add_subcommand("forward", "one forward run");
  forward->require_subcommand(1);
  add_verify_command(*forward, status);
  add_forward_indentation_command(*forward, status);
  add_forward_humerus_command(*forward, status);

  add_fit_permeability_command(app, status);
  add_fit_growth_command(app, status);
  add_compare_command(app, status);
  add_sensitivity_command(app, status);
  add_morphometrics_command(app, status);
  add_stats_command(app, status);
  add_tradeoff_command(app, status);
  add_report_command(app, status);

  try
    {
      app.parse(argc, argv);
    }
  catch (const CLI::ParseError &e) // help and version exit 0; a bad option is bad input (2), as below
    {
      return app.exit(e) == 0 ? 0 : 2;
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
