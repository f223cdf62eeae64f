// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The indentation speed/accuracy study on a small indentation (0.5 µm, a/R = 0.14, 20 s hold) on
// a small sample: levels order by cost, the finer FE level is the closer one, and the closed form
// agrees in this small-strain limit.
#include "forward/ParameterFile.h"
#include "inverse/tradeoff/IndentationTradeoff.h"

#include <gtest/gtest.h>

using namespace jointcal;

TEST(IndentationTradeoff, FinerLevelsAreCloserToTheReference)
{
  const MaterialParameters gel = MaterialParameters::from_file(JOINTCAL_SOURCE_DIR "/configs/gel.prm");
  auto fe = [](const std::string &name, double element) {
    IndentationLevel l{name, "", true, {}};
    l.options.geometry.contact_element_um = element;
    l.options.geometry.sample_radius_um = l.options.geometry.sample_thickness_um = 40;
    l.options.time_step = 0.2;
    return l;
  };
  const std::vector<IndentationLevel> levels = {{"closed-form", "", false, {}}, fe("coarse", 2.0), fe("fine", 1.0),
                                                fe("reference", 0.5)};
  const IndentationTradeoff t = indentation_tradeoff(gel, {0.0, 0.05, 0.5, 25.0}, 20.0, levels, false);
  ASSERT_EQ(t.levels.size(), 4u);
  const auto &closed = t.levels[0], &coarse = t.levels[1], &fine = t.levels[2];
  EXPECT_LT(coarse.seconds, fine.seconds);
  // Element sizes 2, 1 and 0.5 µm: an error C h^p against the 0.5 µm reference shrinks from the
  // coarse to the fine level by (2^p − 0.5^p)/(1 − 0.5^p), 3 for p = 1. Measured: force 2.9, shape
  // 5.1, K0 bias 9.
  EXPECT_GT(coarse.force_error / fine.force_error, 2.5);
  EXPECT_GT(coarse.shape_error / fine.shape_error, 3.0);
  EXPECT_GT(std::abs(coarse.log10_K0_bias / fine.log10_K0_bias), 3.0);
  // Contact radius 3.5 µm: 1 µm elements give the shape to 1 % and K0 to 0.1 decades.
  EXPECT_LT(fine.shape_error, 0.01);
  EXPECT_LT(std::abs(fine.log10_K0_bias), 0.1);
  // Linear theory holds to 3 % here (test_indentation_fe); on a 40 µm sample the bonded substrate
  // stiffens the FE response, so only the shape is compared.
  EXPECT_LT(closed.shape_error, 0.03);
  EXPECT_EQ(t.cheapest_within(1.0).level.name, "closed-form");
  EXPECT_EQ(t.cheapest_within(0.0).level.name, "reference");
}
