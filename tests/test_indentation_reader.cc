// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// Reading indentation curves as instruments write them (the project CSV, delimited text naming its
// units, the TriboScan text export), the segments of a curve (approach, ramp, hold, unloading cut),
// the contact point found from the force, and a one-line "file:line: what" message for every kind
// of bad input.
#include "forward/MaterialParameters.h"
#include "forward/ParameterFile.h"
#include "forward/indentation/SphericalIndentation.h"
#include "inverse/indentation/CurveColumns.h"
#include "inverse/indentation/CurveMetadataFile.h"
#include "inverse/indentation/IndentationReader.h"
#include "inverse/indentation/SyntheticCurve.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <utility>
#include <vector>

using namespace jointcal;

namespace
{
  std::string write(const std::string &name, const std::string &text)
  {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  const CurveCorrections depth_zero{ContactPointMethod::depth, BaselineMethod::none};

  // A ramp to 1 µm over 4 samples, then a hold of `hold` samples.
  std::string ramp_hold(unsigned int hold, const std::string &curve = "")
  {
    std::string text;
    const double depth[] = {0, 0.25, 0.5, 0.75, 1.0};
    for (unsigned int i = 0; i < 5 + hold; ++i)
      text += std::to_string(i) + "," + std::to_string(i < 5 ? depth[i] : 1.0) + "," +
              std::to_string(i < 5 ? 0.2 * i : 0.8 - 0.01 * (i - 4)) + (curve.empty() ? "" : "," + curve) + "\n";
    return text;
  }

  // The InputError message f throws, or "no error".
  std::string message_of(const std::function<void()> &f)
  {
    try
      {
        f();
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "no error";
  }

  std::string error_of(const std::string &name, const std::string &text, std::size_t min_hold = 3)
  {
    return message_of([&] {
      auto curves = read_indentation_curves(write(name, text));
      for (auto &c : curves)
        prepare_curve(c, depth_zero, min_hold);
    });
  }

  // A curve like the TriboScan export of a real sphere indentation: R = 239 µm, 60 Hz, a 2 s
  // approach from −0.44 µm, a 20 s ramp to 4.4 µm, a 60 s hold, a 10 s unloading; a gel-like
  // tissue relaxing by about a fifth over the hold (closed form); force noise 0.3 % of the peak,
  // depth noise 1 nm, a baseline of 2 µN drifting by 5 nN/s, and the depth's zero 0.15 µm before
  // the true contact (the recorded depth reads 0.15 µm there).
  Sampling instrument_sampling(unsigned int seed)
  {
    Sampling s;
    s.rate_hz = 60;
    s.approach_s = 2;
    s.approach_start_depth_um = -0.44;
    s.ramp_rate_um_per_s = 0.22;
    s.hold_depth_um = 4.4;
    s.hold_s = 60;
    s.unload_s = 10;
    s.noise = 0.003;
    s.depth_noise_um = 0.001;
    s.baseline_nN = 2000;
    s.drift_nN_per_s = 5;
    s.depth_offset_um = 0.15;
    s.seed = seed;
    return s;
  }

  MaterialParameters instrument_material()
  {
    MaterialParameters m;
    m.shear_modulus = 270, m.lame_lambda = 270, m.initial_permeability = 1e-2, m.fluid_viscosity = 0.89;
    return m;
  }

  IndentationCurve instrument_curve(const Sampling &s)
  {
    const MaterialParameters m = instrument_material();
    const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 239.0};
    const UnitInterval rule(24);
    return synthetic_curve("export", s, 239.0, [&](double t) {
      return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(), m.consolidation_coefficient(), rule);
    });
  }

  IndentationCurve instrument_curve(unsigned int seed) { return instrument_curve(instrument_sampling(seed)); }

  // The curve written by the project's writer of a testing machine's table, read back.
  IndentationCurve through_testing_machine_table(const IndentationCurve &written, const std::string &name,
                                                 const std::array<std::string, 3> &columns = {},
                                                 bool second_channel = false)
  {
    const std::string file = testing::TempDir() + name;
    write_testing_machine_table(file, written, second_channel);
    auto curves = read_indentation_curves(file, {}, columns);
    EXPECT_EQ(curves.size(), 1u);
    return curves.front();
  }

  bool has_note(const IndentationCurve &c, const std::string &start)
  {
    for (const auto &n : c.prepared.notes)
      if (n.rfind(start, 0) == 0)
        return true;
    return false;
  }
} // namespace

TEST(IndentationReader, ConvertsUnitsAndSplitsCurves)
{
  const std::string file = write("units.csv", "# a comment\ntime_ms,depth_nm,force_mN,curve\n"
                                              "0,0,0,A\n1000,500,0.002,A\n0,0,0,B\n500,250,0.001,B\n");
  const auto curves = read_indentation_curves(file);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].name, "A");
  EXPECT_EQ(curves[0].format, "CSV");
  EXPECT_DOUBLE_EQ(curves[0].time_s[1], 1.0);
  EXPECT_DOUBLE_EQ(curves[0].depth_um[1], 0.5);
  EXPECT_DOUBLE_EQ(curves[0].force_nN[1], 2000.0);
  EXPECT_EQ(curves[1].line[1], 6u);
}

// Headers as `name (unit)` and `name [unit]`, tab and semicolon delimiters, a preamble, blank
// lines, other columns, µ in UTF-8 (micro sign and Greek mu), Latin-1 and as u, decimal commas.
TEST(IndentationReader, ReadsDelimitedTextNamingItsUnits)
{
  const std::string rows = "0\t-80\t0.5\t1\n\n1\t500\t2\t2\n";
  for (const std::string micro : {"\xC2\xB5", "\xCE\xBC", "\xB5", "u"})
    {
      const auto c = read_indentation_curves(write("tab.txt", "Instrument X export\nSample: gel 3\n\n"
                                                              "Time (s)\tDepth (nm)\tLoad (" + micro + "N)\tPiezo (nm)\n" + rows));
      ASSERT_EQ(c.size(), 1u);
      EXPECT_EQ(c[0].format, "tab-separated text");
      EXPECT_DOUBLE_EQ(c[0].depth_um[0], -0.08);
      EXPECT_DOUBLE_EQ(c[0].force_nN[1], 2000.0) << micro;
      EXPECT_EQ(c[0].line[1], 7u);
    }
  const auto c = read_indentation_curves(write("semi.csv", "time [ms];indentation [\xC2\xB5m];force [mN]\n0;0;0\n1000;0,5;0,002\n"));
  EXPECT_EQ(c[0].format, "semicolon-separated text");
  EXPECT_DOUBLE_EQ(c[0].time_s[1], 1.0);
  EXPECT_DOUBLE_EQ(c[0].depth_um[1], 0.5);
  EXPECT_DOUBLE_EQ(c[0].force_nN[1], 2000.0);
}

// The export as the instrument writes it (CRLF, blank lines between rows, a Latin-1 µ) reads back
// to the written precision; a truncated export is refused at its declaration line.
TEST(IndentationReader, RecognisesTheTriboScanExport)
{
  const IndentationCurve written = instrument_curve(1);
  const std::string file = testing::TempDir() + "export.txt";
  write_triboscan_export(file, written);
  const auto read = read_indentation_curves(file);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].format, "TriboScan text export");
  ASSERT_EQ(read[0].time_s.size(), written.time_s.size());
  for (std::size_t i = 0; i < written.time_s.size(); i += 97)
    {
      EXPECT_NEAR(read[0].depth_um[i], written.depth_um[i], 1e-7 * 4.4);
      EXPECT_NEAR(read[0].force_nN[i], written.force_nN[i], 1e-7 * std::abs(written.force_nN[i]) + 1e-9);
      EXPECT_NEAR(read[0].time_s[i], written.time_s[i], 1e-7 * written.time_s[i]);
    }
  EXPECT_EQ(read[0].line.front(), 6u); // date, blank, declaration, header, blank, first row
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.erase(text.rfind("\r\n\r\n") + 2);
  EXPECT_EQ(error_of("truncated.txt", text), testing::TempDir() + "truncated.txt:3: the export declares " +
                                                 std::to_string(written.time_s.size()) + " points, the file holds " +
                                                 std::to_string(written.time_s.size() - 1) +
                                                 " rows (a truncated or edited export?)");
}

TEST(IndentationReader, FindsRampPeakAndHold)
{
  auto curves = read_indentation_curves(write("rh.csv", "time_s,depth_um,force_uN\n" + ramp_hold(20)));
  prepare_curve(curves[0], depth_zero, 10);
  const IndentationCurve &c = curves[0];
  EXPECT_EQ(c.contact, 1u);
  EXPECT_EQ(c.peak, 4u);
  EXPECT_EQ(c.hold_samples(), 20u);
  EXPECT_NEAR(c.ramp_rate_um_per_s, 0.25, 1e-12);
  EXPECT_NEAR(c.contact_time_s, 0.0, 1e-12);
  EXPECT_NEAR(c.peak_time_s, 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.peak_force_nN, 800.0);
}

// Approach (negative depth), ramp, hold and unloading are found; the unloading is cut with a note.
TEST(IndentationReader, SegmentsTheCurveAndCutsTheUnloading)
{
  IndentationCurve c = instrument_curve(2);
  const std::size_t recorded = c.time_s.size();
  prepare_curve(c, {}, 10);
  const CurveSegments &s = c.prepared.segments;
  const double sample = 1 / 60.0;
  // True contact at 2 s, ramp end at 22 s, hold end at 82 s, unloading to 92 s.
  EXPECT_NEAR(s.approach.end_s, 2.0, 2 * sample);
  EXPECT_NEAR(s.ramp.start_s, 2.0, 2 * sample);
  EXPECT_NEAR(s.ramp.end_s, 22.0, 2 * sample);
  EXPECT_NEAR(s.hold.end_s, 82.0, 2 * sample); // the depth leaves the hold within 5 depth-noise SDs
  EXPECT_NEAR(s.unloading.start_s, 82.0, 2 * sample);
  EXPECT_EQ(s.unloading.end, recorded);
  EXPECT_EQ(c.time_s.size(), s.unloading.begin);
  EXPECT_NEAR(double(s.unloading.samples()), 600.0, 2.0);
  ASSERT_FALSE(c.prepared.notes.empty());
  EXPECT_EQ(c.prepared.notes.front().rfind("unloading from t = 82", 0), 0u) << c.prepared.notes.front();
}

// The contact point of instrument-like curves (known: recorded depth 0.15 µm) is recovered within
// its reported 95 % uncertainty in most noise draws, and that uncertainty is small against the
// depth; the baseline at contact is the true offset plus its drift to then, within its noise.
TEST(IndentationReader, DetectsTheContactPointFromTheForce)
{
  const unsigned int draws = 40;
  unsigned int covered = 0;
  double noise_sum = 0;
  for (unsigned int seed = 1; seed <= draws; ++seed)
    {
      IndentationCurve c = instrument_curve(seed);
      prepare_curve(c, {}, 10);
      ASSERT_TRUE(c.prepared.contact_estimate);
      const ContactPointEstimate &e = *c.prepared.contact_estimate;
      EXPECT_LT(e.uncertainty_um, 0.01) << seed; // below 0.25 % of the 4.4 µm depth
      EXPECT_NEAR(e.depth_um, 0.15, 2 * e.uncertainty_um) << seed;
      covered += std::abs(e.depth_um - 0.15) <= e.uncertainty_um;
      // Force noise SD: 0.3 % of the noise-free peak (≈ the measured one).
      const double sd = 0.003 * c.peak_force_nN;
      noise_sum += e.noise_nN / sd;
      // Baseline 2000 nN + 5 nN/s × 2 s at contact, to within twice its reported 95 % uncertainty.
      EXPECT_NEAR(e.baseline_nN, 2010.0, 2 * e.baseline_uncertainty_nN) << seed;
      EXPECT_NEAR(c.contact_time_s, 2.0, 3 * e.uncertainty_um / 0.22) << seed;
    }
  // 95 % intervals: at least 34 of 40 (the binomial 1 % quantile) contain the truth.
  std::printf("contact point within its 95 %% uncertainty in %u of %u draws\n", covered, draws);
  EXPECT_GE(covered, 34u);
  EXPECT_NEAR(noise_sum / draws, 1.0, 0.1);
}

// A tip resting on the surface before contact with a noisy depth signal (crossing zero many
// times), and a one-sample glitch inside the hold: the contact is where the depth leaves zero for
// good, and the hold is not cut at the glitch.
TEST(IndentationReader, NoisyRestingApproachAndHoldGlitch)
{
  Sampling s = instrument_sampling(3);
  s.approach_start_depth_um = 0; // resting at the surface for 2 s
  s.depth_noise_um = 0.002;
  s.unload_s = 0;
  s.depth_offset_um = 0;
  const MaterialParameters m = instrument_material();
  const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 239.0};
  const UnitInterval rule(24);
  IndentationCurve c = synthetic_curve("resting", s, 239.0, [&](double t) {
    return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(), m.consolidation_coefficient(), rule);
  });
  const std::size_t glitch = std::size_t(50 * s.rate_hz); // inside the hold (22-82 s)
  c.depth_um[glitch] -= 0.5;
  const std::size_t recorded = c.time_s.size();
  IndentationCurve by_depth = c;
  prepare_curve(by_depth, depth_zero, 10);
  EXPECT_FALSE(by_depth.prepared.segments.unloading_found());
  EXPECT_EQ(by_depth.time_s.size(), recorded);
  // The depth's own zero: the last zero crossing before the ramp, within a few noise samples of 2 s.
  EXPECT_NEAR(by_depth.time_s[by_depth.contact], 2.0, 0.1);
  EXPECT_NEAR(by_depth.contact_time_s, 2.0, 0.05);
  IndentationCurve dropouts = c;
  prepare_curve(c, {}, 10);
  ASSERT_TRUE(c.prepared.contact_estimate);
  EXPECT_NEAR(c.prepared.contact_estimate->depth_um, 0.0, 2 * c.prepared.contact_estimate->uncertainty_um);
  EXPECT_NEAR(c.contact_time_s, 2.0, 0.05);
  // A dropout of the depth to zero inside the hold is a glitch: nothing is cut and the contact
  // stays. A 3-sample spike in the rest is one too (no preconditioning is cut).
  dropouts.depth_um[glitch + 600] = 0;
  IndentationCurve spike = dropouts;
  for (std::size_t i = 30; i < 33; ++i)
    spike.depth_um[i] += 1.0;
  for (IndentationCurve *g : {&dropouts, &spike})
    {
      prepare_curve(*g, {}, 10);
      EXPECT_EQ(g->prepared.segments.preconditioning.samples(), 0u);
      EXPECT_FALSE(g->prepared.starts_in_contact);
      EXPECT_EQ(g->time_s.size(), recorded);
    }
  EXPECT_DOUBLE_EQ(dropouts.prepared.contact_shift_um, c.prepared.contact_shift_um);
}

// An approach shorter than the preload test's window (6 samples) over a load cell reading 2 µN at
// zero load is an approach, not a record starting in contact: the contact is detected inside the
// record and the offset subtracted as its baseline.
TEST(IndentationReader, AShortApproachIsNoPreload)
{
  Sampling s = instrument_sampling(6);
  s.approach_s = 0.1, s.approach_start_depth_um = -0.022; // 6 samples at 60 Hz, 0.22 um/s
  s.drift_nN_per_s = 0;
  IndentationCurve c = instrument_curve(s);
  prepare_curve(c, {}, 10);
  const CurvePreparation &p = c.prepared;
  EXPECT_FALSE(p.starts_in_contact);
  ASSERT_TRUE(p.contact_estimate);
  std::printf("short approach: contact %.5f +- %.5f um, baseline %.1f +- %.1f nN\n", p.contact_shift_um,
              p.contact_estimate->uncertainty_um, p.baseline_nN, p.contact_estimate->baseline_uncertainty_nN);
  EXPECT_NEAR(p.contact_shift_um, 0.15, 2 * p.contact_estimate->uncertainty_um);
  EXPECT_NEAR(p.baseline_nN, 2000, 2 * p.contact_estimate->baseline_uncertainty_nN);
}

TEST(IndentationReader, BadInputNamesFileAndLine)
{
  const std::string dir = testing::TempDir();
  EXPECT_EQ(error_of("h.csv", "0,0,0\n1,1,1\n"), dir + "h.csv:1: missing header row (first row is '0,0,0')");
  EXPECT_EQ(error_of("c.csv", "time_s,force_uN\n0,0\n"),
            dir + "c.csv:1: missing column 'depth_<unit>' (or name it with --columns depth=NAME)");
  EXPECT_EQ(error_of("u.csv", "time_h,depth_um,force_uN\n"),
            dir + "u.csv:1: unknown unit 'h' in column 'time_h' (known: s, sec, ms, min)");
  EXPECT_EQ(error_of("ub.txt", "Time (h)\tDepth (nm)\tLoad (\xB5N)\n"),
            dir + "ub.txt:1: unknown unit 'h' in column 'Time (h)' (known: s, sec, ms, min)");
  EXPECT_EQ(error_of("ul.txt", "Time (s)\tDepth (nm)\tLoad (\xB5N)\n0\t1\tx\n"),
            dir + "ul.txt:2: column 'Load (uN)': 'x' is not a number");
  EXPECT_EQ(error_of("np.txt", "Number of Points = 99999999999999999999\nTime (s)\tDepth (nm)\tLoad (uN)\n"),
            dir + "np.txt:1: 'Number of Points = 99999999999999999999' is not a count of rows");
  EXPECT_EQ(error_of("s.csv", "time,depth_um,force_uN\n"),
            dir + "s.csv:1: column 'time' has no unit (e.g. time_s or time (s), or a units row under the names)");
  EXPECT_EQ(error_of("two.csv", "time_s,depth_um,force_uN,load_nN\n0,0,0,0\n1,1,1,2\n"),
            dir + "two.csv:1: several force columns ('force_uN', 'load_nN'); choose one with --columns force=NAME");
  EXPECT_EQ(error_of("none.txt", "an export\nwith no header\n"),
            dir + "none.txt: no header row naming the time, depth and force columns with their units (e.g. "
                  "'time_s,depth_um,force_uN' or 'Time (s)', 'Depth (nm)', 'Load (uN)')");
  EXPECT_EQ(error_of("n.csv", "time_s,depth_um,force_uN\n0,0,0\n1,0.5,abc\n"),
            dir + "n.csv:3: column 'force_uN': 'abc' is not a number");
  EXPECT_EQ(error_of("nan.csv", "time_s,depth_um,force_uN\n0,0,0\n1,nan,1\n"),
            dir + "nan.csv:3: column 'depth_um': 'nan' is not finite");
  EXPECT_EQ(error_of("inf.csv", "time_s,depth_um,force_uN\n0,0,inf\n"),
            dir + "inf.csv:2: column 'force_uN': 'inf' is not finite");
  EXPECT_EQ(error_of("t.csv", "time_s,depth_um,force_uN,curve\n0,0,0,A\n1,1,1,A\n1,1,1,A\n"),
            dir + "t.csv:4: time 1 does not increase in curve 'A'");
  EXPECT_EQ(error_of("w.csv", "time_s,depth_um,force_uN\n0,0\n"), dir + "w.csv:2: 2 cells, the header has 3");
  EXPECT_EQ(error_of("w.txt", "Time (s)\tDepth (nm)\tLoad (uN)\n\n0\t1\n"), dir + "w.txt:3: 2 cells, the header has 3");
  EXPECT_EQ(error_of("few.csv", "time_s,depth_um,force_uN\n" + ramp_hold(2), 3),
            dir + "few.csv:8: curve '" + dir + "few.csv': 2 hold samples; the fit needs at least 3");
  EXPECT_EQ(error_of("nohold.csv", "time_s,depth_um,force_uN,curve\n0,0,0,X\n1,0.5,1,X\n2,1,2,X\n"),
            dir + "nohold.csv:4: curve 'X': no hold: the depth rises until the last sample");
  EXPECT_EQ(error_of("flat.csv", "time_s,depth_um,force_uN,curve\n0,0,0,X\n1,0,0,X\n2,0,0,X\n"),
            dir + "flat.csv:4: curve 'X': the depth never changes: no ramp");
  EXPECT_EQ(error_of("empty.csv", "time_s,depth_um,force_uN\n"), dir + "empty.csv:1: no data rows after the header");
  EXPECT_EQ(error_of("blank.csv", ""), dir + "blank.csv: empty file (no header row)");
  EXPECT_EQ(error_of("utf16.txt", std::string("\xFF\xFE" "T\0i\0", 6)),
            dir + "utf16.txt: UTF-16 text; export or save the file as UTF-8 or Latin-1 text");
  EXPECT_EQ(error_of("missing/none.csv", ""), dir + "missing/none.csv: cannot open the file");
  // The detected contact point needs a force that rises along the ramp (a falling one would be
  // taken for a compression recorded negative unless the sign is stated).
  auto curves = read_indentation_curves(write("norise.csv", "time_s,depth_um,force_uN,curve\n0,0,1,X\n1,0.25,1,X\n"
                                                            "2,0.5,1,X\n3,0.75,0.5,X\n4,1,0.5,X\n5,1,0.5,X\n6,1,0.5,X\n"));
  EXPECT_EQ(message_of([&] {
              prepare_curve(curves[0], {ContactPointMethod::detect, BaselineMethod::approach, CompressionSign::positive}, 2);
            }),
            dir + "norise.csv:2: curve 'X': contact point: the force does not rise along the ramp");
}

// A testing machine's table as the project's writer makes it (a preamble, quoted names over a
// units row Sec, mm, N, g, compression negative, a second load channel) reads back to the written
// precision, its compression reversed with a note, and prepares like the curve itself: the same
// contact point to the written precision. Two varying load channels need --columns.
TEST(IndentationReader, ReadsATestingMachineTable)
{
  const IndentationCurve written = instrument_curve(4);
  IndentationCurve c = through_testing_machine_table(written, "machine.csv");
  EXPECT_EQ(c.format, "CSV with a units row");
  EXPECT_EQ(c.line.front(), 4u);
  ASSERT_EQ(c.time_s.size(), written.time_s.size());
  for (std::size_t i = 0; i < c.time_s.size(); i += 97)
    {
      EXPECT_NEAR(c.time_s[i], written.time_s[i], 1e-9 * written.time_s[i]);
      EXPECT_NEAR(c.depth_um[i], -written.depth_um[i], 1e-9 * 4.4);
      EXPECT_NEAR(c.force_nN[i], -written.force_nN[i], 1e-9 * std::abs(written.force_nN[i]));
    }
  EXPECT_TRUE(has_note(c, "force from column 'Load 1' of 'Load 1', 'Load 2' (the only one that varies)"));
  IndentationCurve direct = written;
  prepare_curve(direct, {}, 10);
  prepare_curve(c, {}, 10);
  EXPECT_TRUE(has_note(c, "compression recorded as negative depth and force (detected): both reversed"));
  EXPECT_EQ(c.prepared.depth_sign, -1);
  EXPECT_EQ(c.prepared.force_sign, -1);
  EXPECT_NEAR(c.prepared.contact_shift_um, direct.prepared.contact_shift_um, 1e-6);
  EXPECT_NEAR(c.ramp_rate_um_per_s, direct.ramp_rate_um_per_s, 1e-6 * direct.ramp_rate_um_per_s);
  IndentationCurve stated = through_testing_machine_table(written, "machine.csv");
  prepare_curve(stated, {ContactPointMethod::detect, BaselineMethod::approach, CompressionSign::negative}, 10);
  EXPECT_TRUE(has_note(stated, "compression recorded as negative depth and force (--compression negative)"));
  EXPECT_DOUBLE_EQ(stated.prepared.contact_shift_um, c.prepared.contact_shift_um);

  const std::string dir = testing::TempDir();
  write_testing_machine_table(dir + "two-loads.csv", written, true);
  EXPECT_EQ(message_of([&] { read_indentation_curves(dir + "two-loads.csv"); }),
            dir + "two-loads.csv:2: several force columns ('Load 1', 'Load 2'); choose one with --columns force=NAME");
  const IndentationCurve grams = through_testing_machine_table(written, "grams.csv", {"", "", "Load 2"}, true);
  for (std::size_t i = 0; i < grams.time_s.size(); i += 97)
    EXPECT_NEAR(grams.force_nN[i], -written.force_nN[i], 1e-9 * std::abs(written.force_nN[i]));
}

// Units rows, testing machines' names and units, row-count declarations and column choices: what
// they read as, and the one-line refusals naming file and line.
TEST(IndentationReader, UnitsRowsAndColumnChoices)
{
  const std::string dir = testing::TempDir();
  const auto c = read_indentation_curves(write("names.csv", "\"Test Time\",\"Position\",\"Load\"\n"
                                                            "\"(min)\",\"[um]\",\"(g)\"\n0,0,0\n0.5,1,2\n"));
  EXPECT_DOUBLE_EQ(c[0].time_s[1], 30.0);
  EXPECT_DOUBLE_EQ(c[0].depth_um[1], 1.0);
  EXPECT_DOUBLE_EQ(c[0].force_nN[1], 2 * 9.80665e6); // grams-force
  EXPECT_EQ(c[0].line.front(), 3u);
  const std::string table = "Elapsed Time;Step Time;Disp;Load 2\nsec;sec;mm;N\n0;0;0;0\n1;1;0,001;0,5\n2;0;0,002;1\n";
  const auto steps = read_indentation_curves(write("steps.csv", table));
  EXPECT_DOUBLE_EQ(steps[0].time_s[2], 2.0); // the elapsed time: the step time restarts
  EXPECT_EQ(steps[0].prepared.notes.front(),
            "time from column 'Elapsed Time' of 'Elapsed Time', 'Step Time' (the only one that increases throughout)");
  EXPECT_DOUBLE_EQ(steps[0].force_nN[1], 5e8);
  EXPECT_EQ(error_of("nodata.csv", "\"Elapsed Time\",\"Disp\",\"Load\"\n\"Sec\",\"mm\",\"N\"\n"),
            dir + "nodata.csv:2: no data rows after the header");
  EXPECT_EQ(error_of("unit.csv", "Elapsed Time,Disp,Load\n0,0,0\n"),
            dir + "unit.csv:1: column 'Elapsed Time' has no unit (e.g. time_s or time (s), or a units row under the names)");
  EXPECT_EQ(error_of("unit2.csv", "Elapsed Time,Disp,Load\nSec,feet,N\n0,0,0\n"),
            dir + "unit2.csv:2: unknown unit 'feet' in column 'Disp' (known: um, nm, mm, m)");
  EXPECT_EQ(error_of("count.csv", "Points: 5\nElapsed Time,Disp,Load\nSec,mm,N\n0,0,0\n1,1,1\n2,1,1\n"),
            dir + "count.csv:1: the export declares 5 points, the file holds 3 rows (a truncated or edited export?)");
  EXPECT_EQ(message_of([&] { read_indentation_curves(write("choose.csv", table), {}, {"", "", "Load 3"}); }),
            dir + "choose.csv:1: option --columns: no column 'Load 3' (the columns are 'Elapsed Time', 'Step Time', "
                  "'Disp', 'Load 2')");
  for (const auto &[list, message] : std::vector<std::pair<std::string, std::string>>{
         {"force", "option --columns: 'force' is not QUANTITY=NAME with QUANTITY time, depth or force (e.g. "
                   "--columns force='Load 2')"},
         {"load=Load 2", "option --columns: 'load=Load 2' is not QUANTITY=NAME with QUANTITY time, depth or force "
                         "(e.g. --columns force='Load 2')"},
         {"force=A,force=B", "option --columns: force is chosen twice"}})
    EXPECT_EQ(message_of([&] { parse_column_choice(list); }), message);
  EXPECT_EQ(parse_column_choice(" depth = Disp ,force=Load 2")[2], "Load 2");
}

// A record that starts in contact under a preload (no approach) and is preceded by preconditioning
// cycles: the cycles are cut with a note, the start in contact is said, and the contact point
// (recorded depth 0.15 µm, 1 µm before the first sample's true depth) is extrapolated within its
// 95 % interval in most noise draws (at least 34 of 40, the binomial 1 % quantile); the baseline is
// the force as recorded.
TEST(IndentationReader, PreconditioningAndAPreloadBeforeTheRamp)
{
  const unsigned int draws = 40;
  unsigned int covered = 0;
  for (unsigned int seed = 1; seed <= draws; ++seed)
    {
      Sampling s = instrument_sampling(seed);
      s.baseline_nN = 0, s.drift_nN_per_s = 0; // a load cell zeroed before contact
      s.preload_depth_um = 1.0;
      s.precondition_cycles = 3, s.precondition_depth_um = 0.5;
      IndentationCurve c = instrument_curve(s);
      const std::size_t cycle_samples = std::size_t(std::floor(3 * 2 * 0.5 / 0.22 * 60));
      prepare_curve(c, {}, 10);
      const CurvePreparation &p = c.prepared;
      // Cut where the last cycle's descent is back within half the 2 %-of-range tolerance of its foot.
      EXPECT_LE(p.segments.preconditioning.samples(), cycle_samples);
      EXPECT_GE(p.segments.preconditioning.samples(), cycle_samples - 20);
      EXPECT_TRUE(has_note(c, "preconditioning before t = "));
      EXPECT_TRUE(p.starts_in_contact) << seed;
      EXPECT_TRUE(has_note(c, "the record starts in contact under a preload of "));
      ASSERT_TRUE(p.contact_estimate);
      EXPECT_LT(p.contact_estimate->uncertainty_um, 0.02); // under half a percent of the 4.4 µm depth
      EXPECT_NEAR(p.contact_shift_um, 0.15, 2 * p.contact_estimate->uncertainty_um) << seed;
      covered += std::abs(p.contact_shift_um - 0.15) <= p.contact_estimate->uncertainty_um;
      EXPECT_EQ(p.baseline_source, BaselineSource::none);
      EXPECT_EQ(c.contact, 0u);
      // The ramp began 1 µm / 0.22 µm/s before the record's first sample after the cycles (the
      // first at or after 2 s + 1 µm / 0.22 µm/s of the generator's clock).
      const double first_depth = (std::ceil((2 + 1 / 0.22) * 60) / 60 - 2) * 0.22;
      EXPECT_NEAR(c.contact_time_s, cycle_samples / 60.0 - first_depth / 0.22,
                  2 * p.contact_estimate->uncertainty_um / 0.22);
    }
  std::printf("preload contact within its 95 %% uncertainty in %u of %u draws\n", covered, draws);
  EXPECT_GE(covered, 34u);
}

// A depth resting at its recorded zero before the ramp, with the contact point a little below it
// (as the Hertzian onset finds it when the solid relaxes during the ramp): the resting samples lie
// above the corrected zero, yet they are no part of the ramp. The contact time is the ramp line's
// zero, 0.04 s before the ramp leaves the rest at 5 s (0.25 µm/s), and the contact the first sample
// after it.
TEST(IndentationReader, ARestingDepthAboveTheContactPointIsNotRamp)
{
  std::string text = "time_s,depth_um,force_uN,curve\n";
  for (unsigned int i = 0; i < 6; ++i) // resting at depth 0 for 5 s
    text += std::to_string(i) + ",0,0,A\n";
  for (unsigned int i = 1; i <= 8; ++i) // ramp at 0.25 µm/s to 2 µm, then a hold
    text += std::to_string(5 + i) + "," + std::to_string(0.25 * i) + "," + std::to_string(0.2 * i) + ",A\n";
  for (unsigned int i = 1; i <= 20; ++i)
    text += std::to_string(13 + i) + ",2,1.5,A\n";
  auto curves = read_indentation_curves(write("resting.csv", text));
  read_curve_metadata(write("resting.json", R"({"curves": {"A": {"contact_point_um": -0.01, "baseline_force_uN": 0}}})"),
                      curves);
  prepare_curve(curves[0], {}, 10);
  const IndentationCurve &c = curves[0];
  EXPECT_EQ(c.contact, 5u); // t = 5 s (before the fix: t = 0, the rest taken for ramp)
  EXPECT_NEAR(c.ramp_rate_um_per_s, 0.25, 1e-12);
  EXPECT_NEAR(c.contact_time_s, 5.0 - 0.01 / 0.25, 1e-12);
  EXPECT_NEAR(c.peak_time_s, 13.0, 1e-12);
}

TEST(IndentationReader, MetadataSidecar)
{
  auto curves = read_indentation_curves(write("m.csv", "time_s,depth_um,force_uN,curve\n" + ramp_hold(3, "A") + ramp_hold(3, "B")));
  read_curve_metadata(write("m.json", R"({"indenter_radius_um": 50, "curves": {"B": {"sample_thickness_um": 800,
                                         "contact_point_um": 0.2, "baseline_force_uN": 0.1}}})"), curves);
  EXPECT_DOUBLE_EQ(curves[0].metadata.indenter_radius_um, 50);
  EXPECT_DOUBLE_EQ(curves[1].metadata.sample_thickness_um, 800);
  EXPECT_DOUBLE_EQ(curves[0].metadata.sample_thickness_um, 0);
  EXPECT_FALSE(curves[0].metadata.contact_point_um);
  // A given contact point and baseline replace the detection.
  prepare_curve(curves[1], {}, 3);
  EXPECT_FALSE(curves[1].prepared.contact_estimate);
  EXPECT_DOUBLE_EQ(curves[1].prepared.contact_shift_um, 0.2);
  EXPECT_DOUBLE_EQ(curves[1].prepared.baseline_nN, 100.0);
  EXPECT_EQ(curves[1].contact, 1u); // recorded depth 0.25: the first beyond 0.2
  EXPECT_NEAR(curves[1].depth_um[1], 0.05, 1e-12);
  EXPECT_EQ(message_of([&] { read_curve_metadata(write("bad.json", R"({"radius": 50})"), curves); }),
            testing::TempDir() + "bad.json: unknown key 'radius' (known: indenter_radius_um, sample_thickness_um, "
                                 "contact_point_um, baseline_force_uN)");
}
