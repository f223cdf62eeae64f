// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "inverse/sensitivity/AnalyticScenes.h"

#include <cmath>

namespace jointcal
{
  namespace
  {
    double at(const ParameterValues &p, const std::string &name, const double fallback)
    {
      const auto it = p.find(name);
      return it == p.end() ? fallback : it->second;
    }
  } // namespace

  std::vector<double> IshigamiScene::evaluate(const ParameterValues &p) const
  {
    const double x1 = at(p, "x1", 0), x2 = at(p, "x2", 0), x3 = at(p, "x3", 0);
    const double s2 = std::sin(x2);
    return {std::sin(x1) + a * s2 * s2 + b * std::pow(x3, 4) * std::sin(x1)};
  }

  std::string IshigamiScene::default_ranges() const
  {
    std::string csv = "parameter,unit,nominal,lower,upper,scale,reason\n";
    for (const char *x : {"x1", "x2", "x3"})
      csv += std::string(x) + ",1,0," + std::to_string(-M_PI) + "," + std::to_string(M_PI) +
             ",linear,the test function's uniform input on [-pi, pi]\n";
    return csv;
  }

  // V = a²/8 + bπ⁴/5 + b²π⁸/18 + 1/2; V1 = (1 + bπ⁴/5)²/2, V2 = a²/8, V13 = 8b²π⁸/225.
  nlohmann::json IshigamiScene::exact_indices() const
  {
    const double pi4 = std::pow(M_PI, 4), pi8 = pi4 * pi4;
    const double V = a * a / 8 + b * pi4 / 5 + b * b * pi8 / 18 + 0.5;
    const double V1 = 0.5 * std::pow(1 + b * pi4 / 5, 2), V2 = a * a / 8, V13 = 8 * b * b * pi8 / 225;
    return {{"first_order", {{"x1", V1 / V}, {"x2", V2 / V}, {"x3", 0.0}}},
            {"total", {{"x1", (V1 + V13) / V}, {"x2", V2 / V}, {"x3", V13 / V}}}};
  }

  std::vector<std::string> SobolGScene::parameters() const
  {
    std::vector<std::string> names;
    for (int i = 1; i <= 8; ++i)
      names.push_back("x" + std::to_string(i));
    return names;
  }

  std::vector<double> SobolGScene::evaluate(const ParameterValues &p) const
  {
    double y = 1;
    for (int i = 0; i < 8; ++i)
      y *= (std::abs(4 * at(p, "x" + std::to_string(i + 1), 0.5) - 2) + a[i]) / (1 + a[i]);
    return {y};
  }

  std::string SobolGScene::default_ranges() const
  {
    std::string csv = "parameter,unit,nominal,lower,upper,scale,reason\n";
    for (const auto &x : parameters())
      csv += x + ",1,0.5,0,1,linear,the test function's uniform input on [0, 1]\n";
    return csv;
  }

  // V_i = 1/(3(1 + a_i)²), V = Π(1 + V_i) − 1, S_i = V_i/V, ST_i = V_i Π_{j≠i}(1 + V_j)/V.
  nlohmann::json SobolGScene::exact_indices() const
  {
    double Vi[8], product = 1;
    for (int i = 0; i < 8; ++i)
      Vi[i] = 1.0 / (3 * (1 + a[i]) * (1 + a[i])), product *= 1 + Vi[i];
    const double V = product - 1;
    nlohmann::json first, total;
    for (int i = 0; i < 8; ++i)
      {
        const std::string x = "x" + std::to_string(i + 1);
        first[x] = Vi[i] / V;
        total[x] = Vi[i] * product / (1 + Vi[i]) / V;
      }
    return {{"first_order", first}, {"total", total}};
  }
} // namespace jointcal
