#pragma once
// How far a permeability fit's estimates move when a curve's detected contact point moves by its
// 95 % uncertainty: one Gauss–Newton step from the optimum with that curve's contact moved deeper
// and shallower (its residuals and Jacobian evaluated again, the other curves' kept), half the
// difference of the two steps. The statistical intervals cover the force noise only; this is the
// part of the uncertainty the contact point adds.

#include "inverse/indentation/PermeabilityProblem.h"

#include <Eigen/Dense>

#include <vector>

namespace jointcal
{
  // Per curve, the shift of each free parameter (log10 units, in PermeabilityProblem::free order,
  // parameters only); empty for a curve whose contact point was given or not detected. p is at the
  // optimum with residuals r and Jacobian J; fitted is the material there.
  std::vector<std::vector<double>> contact_point_effect(const std::vector<IndentationCurve> &curves,
                                                        const PermeabilityProblem &p, const Eigen::VectorXd &r,
                                                        const Eigen::MatrixXd &J, const MaterialParameters &fitted,
                                                        const PermeabilityFitOptions &o);
} // namespace jointcal
