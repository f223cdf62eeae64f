// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Analytic test functions with exact variance-based indices, to verify the estimators:
//   Ishigami:  y = sin x1 + a sin² x2 + b x3⁴ sin x1,  x_i ~ U(−π, π)  (a = 7, b = 0.1)
//   Sobol' g:  y = Π (|4 x_i − 2| + a_i)/(1 + a_i),   x_i ~ U(0, 1)    (a = 0, 1, 4.5, 9, 99, 99, 99, 99)
// Their parameters are x1, x2, …; their one observable is y.

#include "inverse/sensitivity/SensitivityScene.h"

namespace jointcal
{
  class IshigamiScene : public SensitivityScene
  {
  public:
    static constexpr double a = 7, b = 0.1;
    std::string name() const override { return "ishigami"; }
    std::string level() const override { return "analytic"; }
    std::vector<std::string> parameters() const override { return {"x1", "x2", "x3"}; }
    std::vector<Observable> observables() const override { return {{"y", "1"}}; }
    std::vector<double> evaluate(const ParameterValues &p) const override;
    nlohmann::json inputs() const override { return {{"a", a}, {"b", b}}; }
    std::string default_ranges() const override;
    std::string default_ranges_source() const override { return "embedded Ishigami ranges"; }
    nlohmann::json exact_indices() const override;
  };

  class SobolGScene : public SensitivityScene
  {
  public:
    static constexpr double a[8] = {0, 1, 4.5, 9, 99, 99, 99, 99};
    std::string name() const override { return "sobol-g"; }
    std::string level() const override { return "analytic"; }
    std::vector<std::string> parameters() const override;
    std::vector<Observable> observables() const override { return {{"y", "1"}}; }
    std::vector<double> evaluate(const ParameterValues &p) const override;
    nlohmann::json inputs() const override { return {{"a", std::vector<double>(a, a + 8)}}; }
    std::string default_ranges() const override;
    std::string default_ranges_source() const override { return "embedded g-function ranges"; }
    nlohmann::json exact_indices() const override;
  };
} // namespace jointcal
