// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The axisymmetric finite-element indentation model: agreement with the closed-form linear
// poroelastic curve in the small-indentation limit, and the forward-difference step of the FE fit
// against central differences.
#include "forward/ParameterFile.h"
#include "forward/indentation/IndentationModel.h"
#include "forward/indentation/SphericalIndentation.h"

#include <gtest/gtest.h>

using namespace jointcal;

namespace
{
  // configs/gel.prm: soft, compressible (μ = λ = 100 kPa, ν = 0.25, K0 = 1e-3 µm²): a²/D ≈ 370 s
  MaterialParameters gel() { return MaterialParameters::from_file(JOINTCAL_SOURCE_DIR "/configs/gel.prm"); }

  // 0.5 µm deep (a/R = 0.14) at 50 nm/s, held 20 s; a sample of 80 µm ≈ 23 a.
  const RampHoldHistory small_indentation{0.0, 0.05, 0.5, 25.0};

  IndentationFeOptions coarse(double element, double size)
  {
    IndentationFeOptions o;
    o.geometry.contact_element_um = element;
    o.geometry.sample_radius_um = o.geometry.sample_thickness_um = size;
    o.time_step = 0.2;
    return o;
  }
} // namespace

TEST(IndentationFe, SmallIndentationMatchesTheClosedForm)
{
  const MaterialParameters m = gel();
  const IndentationForceCurve fe = fe_indentation_curve(m, small_indentation, 20.0, coarse(0.5, 80));
  EXPECT_EQ(fe.statistics.cutbacks, 0u);
  const UnitInterval rule(24);
  // Linear theory holds for a/R → 0 and a half-space; here a/R = 0.14 and the master curve is itself a
  // two-exponential fit: agreement to 3 % from mid-ramp through the hold.
  for (const double t : {5.0, 7.5, 10.0, 12.5, 15.0, 20.0, 25.0, 30.0})
    {
      const double exact = spherical_ramp_hold_force(t, small_indentation, m.shear_modulus, m.poisson_ratio(),
                                                     m.consolidation_coefficient(), rule);
      EXPECT_NEAR(fe.force_at(t) / exact, 1.0, 0.03) << "t = " << t << " s";
    }
}

TEST(IndentationFe, ForwardDifferenceStepSuitsTheModelsNoise)
{
  // d(F(t)/F(t_peak))/d log10 K0 in the hold, from forward differences with a relative step of
  // 1e-6 (Ceres' default, 3e-6 in log10 K0 = −3) and with the fit's 0.02, against central
  // differences of ±0.02.
  MaterialParameters m = gel();
  const IndentationFeOptions o = coarse(1.0, 40);
  auto shape = [&](double log10_K0) {
    m.initial_permeability = std::pow(10.0, log10_K0);
    const IndentationForceCurve f = fe_indentation_curve(m, small_indentation, 20.0, o);
    return f.force_at(20.0) / f.force_at(10.0);
  };
  const double base = shape(-3.0), plus = shape(-2.98), minus = shape(-3.02), tiny = shape(-3.0 + 3e-6);
  const double reference = (plus - minus) / 0.04;
  const double chosen = (plus - base) / 0.02, ceres_default = (tiny - base) / 3e-6;
  EXPECT_NEAR(chosen / reference, 1.0, 0.05);
  // Newton to 1e-10 and an unchanged step sequence keep this model smooth even at 3e-6 (measured
  // 4e-4 off); the fit's 0.02 guards against the jumps of a changed adaptive step sequence.
  EXPECT_NEAR(ceres_default / reference, 1.0, 0.05);
}

TEST(IndentationFe, BadDiscretisationIsNamed)
{
  IndentationFeOptions o = coarse(0.0, 80);
  try
    {
      fe_indentation_curve(gel(), small_indentation, 20.0, o);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_STREQ(e.what(), "parameter 'option --element (contact element size) [um]' = 0 must be a positive finite number");
    }
  o = coarse(0.5, 80);
  o.geometry.grading = 0.9;
  EXPECT_THROW(fe_indentation_curve(gel(), small_indentation, 20.0, o), InputError);
}
