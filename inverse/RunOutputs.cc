// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/RunOutputs.h"

#include "forward/ParameterFile.h"
#include "forward/io/AtomicFile.h"
#include "inverse/Resources.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace jointcal
{
  void draw_report_figure(const std::string &script, const std::string &result, const std::string &figure,
                          std::vector<std::string> &outputs)
  {
    if (figure.empty())
      return;
    std::string path;
    try
      {
        path = resource("reports/" + script);
      }
    catch (const InputError &e) // the result is written: a missing script costs the figure only
      {
        std::fprintf(stderr, "warning: the figure was not drawn: %s\n", e.what());
        return;
      }
    const std::string cmd = "/usr/bin/python3 '" + path + "' '" + result + "' '" + figure + "'";
    if (std::system(cmd.c_str()) == 0)
      outputs.push_back(figure);
    else
      std::fprintf(stderr, "warning: the figure was not drawn (%s failed; it needs python3-matplotlib and "
                           "python3-h5py)\n", cmd.c_str());
  }

  void write_json_summary(const std::string &file, nlohmann::json summary, std::vector<std::string> &outputs)
  {
    summary["outputs"] = outputs;
    write_text_atomically(file, [&](std::ostream &out) { out << summary.dump(2) << '\n'; });
    outputs.push_back(file);
  }

  void print_outputs(const std::vector<std::string> &outputs)
  {
    std::printf("wrote");
    for (std::size_t i = 0; i < outputs.size(); ++i)
      std::printf("%s %s", i ? "," : "", outputs[i].c_str());
    std::printf("\n");
  }

  nlohmann::json finite_or_null(const double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }
} // namespace jointcal
