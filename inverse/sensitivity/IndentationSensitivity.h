// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The indentation scene of the sensitivity analysis: a spherical indenter pushed to a depth over a
// ramp and held (the bundled instrument export's test: R = 239 µm, 4.4 µm in 20 s, 60 s hold, the
// gel of configs/gel.prm with K0 = 1e-2 µm²), at the closed-form level (linear poroelastic
// half-space, docs/model.md (M33)–(M35)) or the finite-element level (the axisymmetric finite-strain
// biphasic model, IndentationModel.h).
// Observables: the peak force [nN]; the fraction relaxed by the end of the hold, 1 − F_end/F_peak;
// the time from the peak to half of that relaxation, F(t½) = (F_peak + F_end)/2 [s]; and the
// peak-normalised force F(t)/F_peak at fixed times from contact (the functional observable).

#include "forward/indentation/IndentationModel.h"
#include "inverse/sensitivity/SensitivityScene.h"

namespace jointcal
{
  class IndentationSensitivity : public SensitivityScene
  {
  public:
    IndentationSensitivity(IndentationModelKind level, double hold_s, const IndentationFeOptions &fe);

    std::string name() const override { return "indentation"; }
    std::string level() const override { return word(indentation_models(), level_); }
    std::vector<std::string> parameters() const override;
    std::vector<std::string> unseen() const override;
    std::vector<Observable> observables() const override;
    FunctionalObservable functional() const override;
    std::vector<double> evaluate(const ParameterValues &p) const override;
    nlohmann::json inputs() const override;
    std::string default_ranges() const override;
    std::string default_ranges_source() const override { return "configs/sensitivity-indentation.csv (embedded)"; }

  private:
    IndentationModelKind level_;
    double hold_s_;
    IndentationFeOptions fe_;
    std::vector<double> times_s_;
  };
} // namespace jointcal
