// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Bad parameters are rejected with one line naming the parameter, file and line.
#include "forward/GrowthParameters.h"
#include "forward/MaterialParameters.h"
#include "forward/ParameterFile.h"
#include "forward/SolverParameters.h"
#include "forward/io/InputIdentity.h"
#include "forward/humerus/HumerusConfiguration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace jointcal;

namespace
{
  std::string error_of(const std::string &text)
  {
    dealii::ParameterHandler prm;
    MaterialParameters::declare(prm);
    GrowthParameters::declare(prm);
    SolverParameters::declare(prm);
    try
      {
        parse_parameter_text(prm, text);
        MaterialParameters m;
        m.parse(prm);
        GrowthParameters g;
        g.parse(prm);
        SolverParameters s;
        s.parse(prm);
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(Parameters, DefaultsAreValid) { EXPECT_EQ(error_of(""), ""); }

TEST(Parameters, SolidFractionOutsideUnitInterval)
{
  EXPECT_EQ(error_of("subsection Material\n set initial solid fraction = 1.2\nend\n"),
            "parameter 'Material/initial solid fraction' = 1.2 must lie in (0, 1)");
  EXPECT_EQ(error_of("subsection Material\n set initial solid fraction = 0\nend\n"),
            "parameter 'Material/initial solid fraction' = 0 must lie in (0, 1)");
}

TEST(Parameters, NegativeModulus)
{
  EXPECT_EQ(error_of("subsection Material\n set shear modulus [kPa] = -5\nend\n"),
            "parameter 'Material/shear modulus [kPa]' = -5 must be a positive finite number");
  EXPECT_EQ(error_of("subsection Material\n set Lame lambda [kPa] = -1e3\nend\n"),
            "parameter 'Material/Lame lambda [kPa]' = -1000 must be a non-negative finite number");
}

TEST(Parameters, ZeroTimeStep)
{
  EXPECT_EQ(error_of("subsection Time stepping\n set time step [s] = 0\nend\n"),
            "parameter 'Time stepping/time step [s]' = 0 must be a positive finite number");
}

TEST(Parameters, GrowthFamilyOutsideItsRangeIsRefusedByName)
{
  EXPECT_EQ(error_of("subsection Growth\n set mechanical exponent = 0\nend\n"),
            "parameter 'Growth/mechanical exponent' = 0 must be a positive finite number");
  EXPECT_EQ(error_of("subsection Growth\n set stimulus reference = -1\nend\n"),
            "parameter 'Growth/stimulus reference' = -1 must be a positive finite number");
  EXPECT_EQ(error_of("subsection Growth\n set treated mechanosensitivity = 1.5\nend\n"),
            "parameter 'Growth/treated mechanosensitivity' = 1.5 must lie in [0, 1]");
  // b(χ) = 1 − 3χ + χ² is negative from χ = 0.382 on; its least value on [0, 1] is at χ = 1 (b' = 0 at 1.5).
  EXPECT_EQ(error_of("subsection Growth\n set biological profile c1 = -3\n set biological profile c2 = 1\nend\n"),
            "parameter 'Growth/biological profile' gives b(1) = -1 < 0 within the joint (χ in [0, 1]): growth would "
            "resorb tissue");
  // An interior minimum: b(χ) = 1 − 2.2χ + 1.2χ³ has b' = 0 at χ = 0.7817, where b = −0.147.
  const std::string interior = error_of("subsection Growth\n set biological profile c1 = -2.2\n set biological profile c3 = 1.2\nend\n");
  EXPECT_EQ(interior.rfind("parameter 'Growth/biological profile' gives b(0.78", 0), 0u) << interior;
  EXPECT_EQ(error_of("subsection Growth\n set biological profile c0 = 0.14\n set biological profile c1 = -0.87\n"
                     " set biological profile c2 = 4.40\n set biological profile c3 = -2.66\nend\n"),
            ""); // the paper's code's defaults: positive on [0, 1]
}

TEST(Parameters, BiologicalFieldIsReadFromItsFileOrRefusedNamingTheLine)
{
  const std::string file = testing::TempDir() + "density.csv";
  const auto field = [&](const std::string &rows, const std::string &more = "") {
    std::ofstream(file) << "x_um,y_um,z_um,b\n" << rows;
    return error_of("subsection Growth\n set biological field = " + file + "\n" + more + "end\n");
  };
  EXPECT_EQ(field("0,0,0,1\n0,0,100,2\n"), "");
  EXPECT_EQ(field("0,0,0,1\n0,0,100,-2\n"), file + ":3: column 'b': -2 < 0 (growth would resorb tissue)");
  EXPECT_EQ(field("0,0,nan,1\n"), file + ":2: column 'z_um': 'nan' is not finite");
  EXPECT_EQ(field("0,0,1\n"), file + ":2: 3 cells, the header has 4");
  EXPECT_EQ(field(""), file + ": no samples (a biological field needs at least one row under its header)");
  EXPECT_EQ(field("0,0,0,1\n", " set biological profile c1 = 0.5\n"),
            "parameters 'Growth/biological field' and 'Growth/biological profile': set one of them, not both (the "
            "field replaces the profile)");
  std::ofstream(file) << "x,y,z,density\n0,0,0,1\n";
  EXPECT_EQ(error_of("subsection Growth\n set biological field = " + file + "\nend\n"),
            file + ":1: no column 'x_um' (a biological field has columns x_um, y_um, z_um, b)");
  EXPECT_EQ(error_of("subsection Growth\n set biological field = /no/such/density.csv\nend\n"),
            "/no/such/density.csv: cannot open the file");

  // Read, the field is the growth's, and its content is part of the journal identity.
  std::ofstream(file) << "x_um,y_um,z_um,b\n0,0,0,1\n0,0,100,3\n";
  dealii::ParameterHandler prm;
  GrowthParameters::declare(prm);
  parse_parameter_text(prm, "subsection Growth\n set biological field = " + file + "\nend\n");
  GrowthParameters g;
  g.parse(prm);
  ASSERT_TRUE(g.field);
  EXPECT_EQ(g.field->size(), 2u);
  EXPECT_EQ(g.biological_factor({0, 0, 100}), 3.0);
  EXPECT_EQ(identity(g).at("biological_field"), hash_or_none(file));
  EXPECT_FALSE(identity(GrowthParameters{}).contains("biological_field")); // journals without a field stay valid
}

// deal.II's Selection pattern lets a brace inside a word through; the word must still be one of the list.
TEST(Parameters, SelectionOutsideItsWordsIsRefusedByName)
{
  EXPECT_EQ(error_of("subsection Growth\n set law = press{ure\nend\n"),
            "parameter 'Growth/law' = press{ure must be one of none, constant, pressure, seepage divergence, stretch, tension");
  EXPECT_EQ(error_of("subsection Growth\n set volume convention = consist{ent\nend\n"),
            "parameter 'Growth/volume convention' = consist{ent must be consistent or paper");
}

TEST(Parameters, NaNPermeabilityIsRejectedWhereItStands)
{
  const std::string msg = error_of("subsection Material\n set initial permeability [um^2] = nan\nend\n");
  EXPECT_EQ(msg.rfind("<embedded parameters>:2: The entry value nan for the entry named initial permeability [um^2]", 0), 0u)
    << msg;
  EXPECT_THROW(require_positive("Material/initial permeability [um^2]", std::nan("")), InputError);
}

TEST(Parameters, MalformedFileNamesFileAndLine)
{
  const std::string file = testing::TempDir() + "/bad.prm";
  std::ofstream(file) << "subsection Material\n  set shear modulus [kPa] = soft\nend\n";
  dealii::ParameterHandler prm;
  MaterialParameters::declare(prm);
  try
    {
      parse_parameter_file(prm, file);
      FAIL();
    }
  catch (const InputError &e)
    {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(file + ":2: The entry value soft for the entry named shear modulus [kPa]", 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
}

TEST(Parameters, UnknownParameterIsNamed)
{
  const std::string msg = error_of("subsection Material\n set youngs modulus = 3\nend\n");
  EXPECT_NE(msg.find("youngs modulus"), std::string::npos) << msg;
}

TEST(Parameters, ShippedPaperConfigurationParses)
{
  dealii::ParameterHandler prm;
  MaterialParameters::declare(prm);
  GrowthParameters::declare(prm);
  SolverParameters::declare(prm);
  HumerusLoading::declare(prm);
  parse_parameter_file(prm, JOINTCAL_SOURCE_DIR "/configs/paper.prm");
  MaterialParameters m;
  m.parse(prm);
  GrowthParameters g;
  g.parse(prm);
  EXPECT_NEAR(m.poisson_ratio(), 0.490196, 1e-6);
  EXPECT_EQ(g.law, GrowthLawKind::pressure);
  HumerusLoading l;
  l.parse(prm);
  const HumerusLoading scene; // docs/model.md (M25)–(M28)
  for (const auto &p : load_parameters())
    EXPECT_EQ(p.of(l), p.of(scene)) << p.name;
}

// The joint loading is set in a file's section Loading, checked there by name, and bounded as a
// fit's free parameter by its anatomical range.
TEST(Parameters, LoadingIsSetInAFileAndBoundedByAnatomy)
{
  const std::string file = testing::TempDir() + "jointcal-loading.prm";
  std::ofstream(file) << "subsection Loading\n  set radius azimuth start [deg] = 290\n  set q min [kPa] = -30\nend\n";
  const HumerusConfiguration c = read_humerus_configuration(file);
  EXPECT_EQ(c.loading.radius_patch.azimuth_start_deg, 290.0);
  EXPECT_EQ(c.loading.q_min_kPa, -30.0);
  EXPECT_EQ(c.loading.radius_patch.azimuth_end_deg, 190.0); // not set: the scene's
  const std::string bad = testing::TempDir() + "jointcal-loading-bad.prm";
  std::ofstream(bad) << "subsection Loading\n  set q max [kPa] = 5\nend\n";
  try
    {
      read_humerus_configuration(bad);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), bad + ": parameter 'Loading/q max [kPa]' = 5 must be compressive (<= 0 kPa)");
    }
  const LoadParameter &azimuth = load_parameter("radius_azimuth_start");
  EXPECT_NO_THROW(check_within_anatomy(azimuth, 290));
  try
    {
      check_within_anatomy(azimuth, 110);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), "load parameter 'radius_azimuth_start' = 110 is outside its range [180, 360]: "
                                       "the radial head articulates on the lateral (radius) half of the distal "
                                       "humerus, azimuth 180-360 deg in the FE frame");
    }
  EXPECT_THROW(load_parameter("elbow_angle"), InputError);
}

// A parameter file changes only what it sets: the humerus commands' own defaults (pressure-driven
// growth, fixed steps, factorisation reuse) stay in force for everything else.
TEST(Parameters, FileAppliesOnTopOfTheCommandDefaults)
{
  const std::string file = testing::TempDir() + "jointcal-material-only.prm";
  std::ofstream(file) << "subsection Material\n  set shear modulus [kPa] = 3000\nend\n";
  const HumerusConfiguration c = read_humerus_configuration(file);
  const HumerusConfiguration d = humerus_defaults();
  EXPECT_EQ(c.material.shear_modulus, 3000.0);
  EXPECT_EQ(c.material.lame_lambda, d.material.lame_lambda);
  EXPECT_EQ(c.growth.law, GrowthLawKind::pressure);
  EXPECT_EQ(c.growth.biological_rate, d.growth.biological_rate);
  EXPECT_FALSE(c.solver.adaptive_time_step);
  EXPECT_TRUE(c.solver.reuse_factorisation);
  EXPECT_EQ(identity(read_humerus_configuration("")), identity(d));
}

// Every solver setting can be set in a file, and is checked there.
TEST(Parameters, EverySolverSettingIsAParameter)
{
  EXPECT_EQ(error_of("subsection Newton\n set krylov tolerance = 2\nend\n"),
            "parameter 'Newton/krylov tolerance' = 2 must lie in (0, 1)");
  EXPECT_EQ(error_of("subsection Time stepping\n set min time step [s] = 1\n set max time step [s] = 0.1\nend\n"),
            "parameter 'Time stepping/min time step [s]' = 1 must not exceed 'max time step [s]' = 0.10000000000000001");
  EXPECT_EQ(error_of("subsection Growth\n set biological rate [1/s] = -1\nend\n"),
            "parameter 'Growth/biological rate [1/s]' = -1 must be a non-negative finite number");
  dealii::ParameterHandler prm;
  SolverParameters::declare(prm);
  parse_parameter_text(prm, "subsection Newton\n set residual line search = true\n set krylov iterations = 0\nend\n"
                            "subsection Time stepping\n set easy iterations = 6\nend\n");
  SolverParameters s;
  s.parse(prm);
  EXPECT_TRUE(s.residual_line_search);
  EXPECT_EQ(s.krylov_iterations, 0u);
  EXPECT_EQ(s.easy_iterations, 6u);
}
