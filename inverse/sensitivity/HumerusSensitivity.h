// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The humerus scene of the sensitivity analysis: the growth model of the fit (GrowthModel.h) at
// level (a) extrapolated or (b) equilibrium. Parameters: the rates k_b, k_m and the horizon S,
// which only recombine the response cycles (cheap), and the material (K0, μ, λ) and loading
// (q_min, q_max, the patches' angular radii), each change of which needs three new cycles.
// Observables: the four epicondyle metrics of both groups (control ← (k_b, k_m), GSK101 ←
// (k_b, α k_m), α = 0 in the paper), the largest growth ϑ − 1 = S max Δϑ of the control, and its largest surface displacement [µm].

#include "forward/humerus/GrowthResponse.h"
#include "forward/humerus/GrowthModel.h"
#include "forward/humerus/HumerusConfiguration.h"
#include "inverse/sensitivity/SensitivityScene.h"

#include <memory>

namespace jointcal
{
  class HumerusSensitivity : public SensitivityScene
  {
  public:
    HumerusSensitivity(const HumerusCycleParameters &scene, const HumerusConfiguration &configuration,
                       const GrowthModelSettings &model, double reference_kb, double reference_km, bool progress);

    std::string name() const override { return "humerus"; }
    std::string level() const override { return word(growth_fidelities(), model_.fidelity); }
    std::vector<std::string> parameters() const override;
    std::vector<Observable> observables() const override;
    std::vector<double> evaluate(const ParameterValues &p) const override;
    nlohmann::json inputs() const override;
    std::string default_ranges() const override;
    std::string default_ranges_source() const override { return "configs/sensitivity-humerus.csv (embedded)"; }
    std::string shared_work(const ParameterValues &p) const override;
    std::string plan(const std::vector<ParameterValues> &points) const override;

  private:
    struct Loading // what the response cycles depend on
    {
      HumerusCycleParameters scene;
      MaterialParameters material;
    };
    Loading loading(const ParameterValues &p) const;
    const GrowthResponse &response(const ParameterValues &p) const; // run or cached

    HumerusCycleParameters scene_;
    HumerusConfiguration configuration_;
    GrowthModelSettings model_;
    double reference_kb_, reference_km_;
    bool progress_;
    mutable std::map<std::string, std::shared_ptr<const GrowthResponse>> responses_; // by shared_work key
    mutable double seconds_per_cycle_ = 0;
  };
} // namespace jointcal
