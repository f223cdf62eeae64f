// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The printout of a sensitivity result tree (SensitivityAnalysis.h): per observable a table of the
// method's indices with their 95 % intervals, the ranking, the Fisher summary and the warnings.
#include "inverse/sensitivity/SensitivityAnalysis.h"

#include <cmath>

namespace jointcal
{
  namespace
  {
    using nlohmann::json;

    std::string number(const json &v)
    {
      if (!v.is_number())
        return "-";
      char text[32];
      std::snprintf(text, sizeof text, "%.3g", v.get<double>());
      return text;
    }

    std::string with_interval(const json &e)
    {
      if (!e.at("lower95").is_number())
        return number(e.at("value"));
      return number(e.at("value")) + " [" + number(e.at("lower95")) + ", " + number(e.at("upper95")) + "]";
    }
  } // namespace

  void print_sensitivity(const json &tree, std::FILE *out)
  {
    const json &cost = tree.at("cost");
    std::fprintf(out, "\nsensitivity: %s scene, %s level, method %s; %s evaluations (%s journaled, %s failed) on %s "
                      "rank(s) in %.1f s\n",
                 tree.at("scene").get<std::string>().c_str(), tree.at("level").get<std::string>().c_str(),
                 tree.at("method").get<std::string>().c_str(), cost.at("evaluations").dump().c_str(),
                 cost.at("resumed").dump().c_str(), cost.at("failed").dump().c_str(), cost.at("ranks").dump().c_str(),
                 cost.at("seconds").get<double>());
    if (!tree.at("complete").get<bool>())
      {
        std::fprintf(out, "  stopped by the time limit before every evaluation was done: no indices yet; run the "
                          "same command with --resume to go on\n");
        return;
      }
    const auto &names = tree.at("parameters").at("names");
    const json *exact = tree.contains("exact") && tree.at("method") == "sobol" ? &tree["exact"] : nullptr;
    for (const auto &name_json : tree.at("observables").at("names"))
      {
        const std::string observable = name_json.get<std::string>();
        const json &per_parameter = tree.at("indices").at(observable);
        std::fprintf(out, "\n  %s\n    %-22s", observable.c_str(), "parameter");
        const json &first = per_parameter.begin().value();
        for (const auto &[index, unused] : first.items())
          std::fprintf(out, " %-30s", index.c_str());
        if (exact)
          std::fprintf(out, " exact (first order, total)");
        std::fprintf(out, "\n");
        for (const auto &name : names)
          {
            const std::string n = name.get<std::string>();
            std::fprintf(out, "    %-22s", n.c_str());
            for (const auto &[index, e] : per_parameter.at(n).items())
              std::fprintf(out, " %-30s", with_interval(e).c_str());
            if (exact)
              std::fprintf(out, " %s, %s", number((*exact)["first_order"][n]).c_str(),
                           number((*exact)["total"][n]).c_str());
            std::fprintf(out, "\n");
          }
        std::string ranking;
        for (const auto &n : tree.at("ranking").at(observable))
          ranking += (ranking.empty() ? "" : " > ") + n.get<std::string>();
        std::fprintf(out, "    ranking: %s\n", ranking.c_str());
      }
    if (tree.contains("fisher"))
      {
        const json &f = tree["fisher"];
        std::fprintf(out, "\n  Fisher information at %.3g %% relative noise on each of %s observations (ln parameters):\n",
                     100 * f.at("noise_relative").get<double>(), f.at("observations").dump().c_str());
        for (std::size_t i = 0; i < names.size(); ++i)
          std::fprintf(out, "    %-22s 95 %% half-width %s decades%s\n", names[i].get<std::string>().c_str(),
                       number(f["half_width95_decades"][i]).c_str(),
                       f["determined"][i].get<int>() ? "" : " (not determined)");
        if (f.contains("combinations"))
          for (const auto &c : f["combinations"])
            std::fprintf(out, "    determined: %s\n", c.get<std::string>().c_str());
        if (f.contains("undetermined_combinations"))
          for (const auto &c : f["undetermined_combinations"])
            std::fprintf(out, "    not determined: %s\n", c.get<std::string>().c_str());
        std::string list;
        for (const auto &n : f["unidentifiable"])
          list += (list.empty() ? "" : ", ") + n.get<std::string>();
        std::fprintf(out, "    practically unidentifiable (95 %% half-width above one decade): %s\n",
                     list.empty() ? "none" : list.c_str());
      }
    for (const auto &w : tree.at("warnings"))
      std::fprintf(out, "  warning: %s\n", w.get<std::string>().c_str());
  }
} // namespace jointcal
