// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/cli/ReportCommand.h"

#include "forward/io/RunRecord.h"
#include "inverse/Resources.h"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace jointcal
{
  namespace
  {
    // Runs reports/html_report.py with these arguments; its exit status (1 if it could not run).
    int run_html_report(const std::vector<std::string> &arguments)
    {
      std::string command = "/usr/bin/python3 " + shell_quoted(resource("reports/html_report.py"));
      for (const auto &a : arguments)
        command += " " + shell_quoted(a);
      const int status = std::system(command.c_str());
      if (status == -1 || !WIFEXITED(status))
        return 1;
      if (WEXITSTATUS(status) == 127)
        std::fprintf(stderr, "jointcal: /usr/bin/python3 is missing (the report needs python3-matplotlib and python3-h5py)\n");
      return WEXITSTATUS(status);
    }
  } // namespace

  int write_report(const std::string &result, const std::string &page) { return run_html_report({result, page}); }

  int write_report_index(const std::string &index, const std::vector<std::string> &results)
  {
    std::vector<std::string> arguments = {"--index", index};
    arguments.insert(arguments.end(), results.begin(), results.end());
    return run_html_report(arguments);
  }

  void add_report_command(CLI::App &app, int &status)
  {
    auto result = std::make_shared<std::string>(), page = std::make_shared<std::string>();
    auto *cmd = app.add_subcommand("report", "a self-contained HTML page of any result file (figures embedded, "
                                             "estimates, warnings, inputs with their hashes, the command line), "
                                             "drawn from the file alone");
    cmd->add_option("RESULT", *result, "HDF5 result file of any jointcal command")->required();
    cmd->add_option("-o,--output", *page, "HTML page (default: RESULT with .html for .h5)");
    cmd->callback([result, page, &status]() {
      const std::string out = page->empty() ? std::filesystem::path(*result).replace_extension(".html").string() : *page;
      status = write_report(*result, out);
      if (status == 0)
        std::printf("wrote %s\n", out.c_str());
    });
  }
} // namespace jointcal
