// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Material constants of the biphasic tissue (Table C.1; docs/model.md, Parameters and units). Units: µm, s, kPa.

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace jointcal
{
  struct MaterialParameters
  {
    double shear_modulus = 2.0e3;          // μ [kPa]
    double lame_lambda = 1.0e5;            // λ [kPa]
    double initial_solid_fraction = 0.17;  // n0S [-]
    double initial_permeability = 1.0e-3;  // K0 [µm²]
    double fluid_viscosity = 0.89;         // μ_f [kPa·s] (the paper's value, 10⁶ × water)
    double permeability_exponent = 1.0;    // κ [-]

    // k = K0/μ_f [µm⁴/(nN·s)]: the only combination of K0 and μ_f the equations see.
    double hydraulic_permeability() const { return initial_permeability / fluid_viscosity; }
    double aggregate_modulus() const { return lame_lambda + 2.0 * shear_modulus; }         // H_A
    double poisson_ratio() const { return lame_lambda / (2.0 * (lame_lambda + shear_modulus)); }
    double consolidation_coefficient() const { return hydraulic_permeability() * aggregate_modulus(); }

    // The entries of this section with `defaults` as their defaults (a file then changes only what it sets).
    static void declare(dealii::ParameterHandler &prm, const MaterialParameters &defaults);
    static void declare(dealii::ParameterHandler &prm) { declare(prm, MaterialParameters()); }
    void parse(dealii::ParameterHandler &prm);
    // Throws std::invalid_argument naming the offending parameter.
    void validate() const;
    // The Material section of a parameter file (any of the project's sections may be present).
    static MaterialParameters from_file(const std::string &file);
  };
} // namespace jointcal
