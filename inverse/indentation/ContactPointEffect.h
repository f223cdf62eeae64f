// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// How far a permeability fit's estimates move with a curve's detected contact point and baseline:
// their 95 % uncertainties and correlation (the Hertzian onset fit, ContactPoint.h) carried through
// the fit linearly. The estimates' derivatives with respect to the contact depth and the baseline
// force are central differences of one Gauss–Newton step from the optimum with that curve moved
// each way (its residuals and Jacobian evaluated again, the other curves' kept). The statistical
// intervals cover the force noise only; this is the part of the uncertainty the contact point adds.

#include "inverse/indentation/PermeabilityProblem.h"

#include <Eigen/Dense>

#include <vector>

namespace jointcal
{
  // Per curve, the 95 % half-width each free parameter (log10 units, in PermeabilityProblem::free
  // order, parameters only) inherits from the contact point and baseline; empty for a curve whose
  // contact point was given. p is at the optimum with residuals r and Jacobian J; fitted is the
  // material there.
  std::vector<std::vector<double>> contact_point_effect(const std::vector<IndentationCurve> &curves,
                                                        const PermeabilityProblem &p, const Eigen::VectorXd &r,
                                                        const Eigen::MatrixXd &J, const MaterialParameters &fitted,
                                                        const PermeabilityFitOptions &o);
} // namespace jointcal
