// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
// The evaluation journal: records survive an interruption (a torn last line is dropped), a journal
// of other inputs is refused, and an FE permeability fit resumed from its journal repeats no solve
// and ends where the uninterrupted fit ended.
#include "forward/ParameterFile.h"
#include "forward/indentation/SphericalIndentation.h"
#include "inverse/EvaluationJournal.h"
#include "inverse/JournaledCache.h"
#include "inverse/Version.h"
#include "inverse/indentation/PermeabilityFit.h"
#include "inverse/indentation/SyntheticCurve.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

using namespace jointcal;

namespace
{
  std::string temporary(const std::string &name) { return testing::TempDir() + "jointcal-" + name; }

  std::vector<std::string> lines_of(const std::string &file)
  {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
    return lines;
  }

  // The first `keep` lines of a file, then half of the next one, as a kill during a write leaves it.
  void interrupt(const std::string &file, std::size_t keep)
  {
    const auto lines = lines_of(file);
    std::ofstream out(file, std::ios::trunc);
    for (std::size_t i = 0; i < keep; ++i)
      out << lines[i] << '\n';
    out << lines[keep].substr(0, lines[keep].size() / 2);
  }
} // namespace

TEST(EvaluationJournal, ResumesTheFinishedRecordsAndDropsATornOne)
{
  const std::string file = temporary("journal.jsonl");
  const nlohmann::json inputs = {{"data", "abc"}, {"step", 0.25}};
  {
    EvaluationJournal j(file, inputs, false);
    for (int i = 0; i < 3; ++i)
      j.append({{"x", 0.1 * i}, {"f", {1.0 / 3.0, i}}});
  }
  interrupt(file, 3); // header and two records whole, the third torn
  {
    EvaluationJournal j(file, inputs, true);
    ASSERT_EQ(j.resumed().size(), 2u);
    EXPECT_EQ(j.resumed()[1].at("f")[0].get<double>(), 1.0 / 3.0); // doubles round-trip exactly
    j.append({{"x", 0.2}});
  }
  EXPECT_EQ(lines_of(file).size(), 4u);
  EXPECT_EQ(EvaluationJournal(file, inputs, true).resumed().size(), 3u);
  EXPECT_TRUE(EvaluationJournal(file, inputs, false).resumed().empty()); // a new run replaces it
  EXPECT_EQ(lines_of(file).size(), 1u);
}

// Two caches share one journal, each finding its own records by its key fields; an evaluation is
// done once per key, and a resumed run finds it (a key of a double read back matches exactly).
TEST(JournaledCache, EvaluatesEachKeyOnceAndFindsItsOwnRecordsOnResume)
{
  const std::string file = temporary("cache.jsonl");
  const nlohmann::json inputs = {{"data", "abc"}};
  int evaluations = 0;
  const auto evaluate = [&evaluations]() {
    ++evaluations;
    return nlohmann::json{{"value", 1.0 / 3.0}};
  };
  {
    EvaluationJournal journal(file, inputs, false);
    JournaledCache points(&journal, {"x"}), cycles(&journal, {"cycle", "kb"});
    EXPECT_FALSE(points.get({{"x", {0.1, 1e-5 / 3}}}, evaluate).resumed);
    EXPECT_FALSE(points.get({{"x", {0.1, 1e-5 / 3}}}, evaluate).resumed); // this run's: not again
    cycles.get({{"cycle", "mechanical"}, {"kb", 0.1}}, evaluate);
    EXPECT_EQ(evaluations, 2);
    EXPECT_EQ(points.find({{"x", {0.1, 1e-5 / 3 * (1 + 1e-15)}}}), nullptr);
  }
  EvaluationJournal journal(file, inputs, true);
  ASSERT_EQ(journal.resumed().size(), 2u);
  JournaledCache points(&journal, {"x"}), cycles(&journal, {"cycle", "kb"});
  EXPECT_EQ(points.resumed(), 1u);
  EXPECT_EQ(cycles.resumed(), 1u);
  const JournaledCache::Entry &e = points.get({{"x", {0.1, 1e-5 / 3}}}, evaluate);
  EXPECT_TRUE(e.resumed);
  EXPECT_EQ(e.record.at("value").get<double>(), 1.0 / 3.0);
  EXPECT_EQ(evaluations, 2);
  EXPECT_EQ(cycles.find({{"cycle", "mechanical"}, {"kb", 0.2}}), nullptr);
}

TEST(EvaluationJournal, RefusesAJournalOfOtherInputs)
{
  const std::string file = temporary("other.jsonl");
  EvaluationJournal(file, {{"data", "abc"}}, false).append({{"x", 1}});
  try
    {
      EvaluationJournal(file, {{"data", "abd"}}, true);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), file + ":1: the journal belongs to other inputs (data is \"abc\" in the "
                                              "journal, \"abd\" now); "
                                              "give the options it was written with, or start without it");
    }
  // A journal written by another version of the program is refused too.
  std::string header = lines_of(file).at(0);
  const std::string version = version_string();
  header.replace(header.find(version), version.size(), "jointcal 0.0");
  std::ofstream(file) << header << "\n";
  try
    {
      EvaluationJournal(file, {{"data", "abc"}}, true);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), file + ":1: the journal belongs to other inputs (program is \"jointcal 0.0\" "
                                              "in the journal, \"" + version + "\" now); start without it");
    }
  EvaluationJournal(file, {{"data", "abc"}}, false);
  std::ofstream(file, std::ios::app) << "{\"x\": \n{}\n";
  try
    {
      EvaluationJournal(file, {{"data", "abc"}}, true);
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_EQ(std::string(e.what()), file + ":2: malformed journal record");
    }
}

TEST(EvaluationJournal, AResumedFeFitRepeatsNoSolve)
{
  // A short gel curve (0.5 µm, held 20 s) fitted with a coarse FE model from K0 = 3e-3.
  MaterialParameters m = MaterialParameters::from_file(JOINTCAL_SOURCE_DIR "/configs/gel.prm");
  Sampling s;
  s.rate_hz = 2;
  s.ramp_rate_um_per_s = 0.05;
  s.hold_depth_um = 0.5;
  s.hold_s = 20;
  const RampHoldHistory h{s.approach_s, s.ramp_rate_um_per_s, s.hold_depth_um, 25.0};
  const UnitInterval rule(24);
  IndentationCurve c = synthetic_curve("gel", s, 25.0, [&](double t) {
    return spherical_ramp_hold_force(t, h, m.shear_modulus, m.poisson_ratio(), m.consolidation_coefficient(), rule);
  });
  prepare_curve(c, {ContactPointMethod::depth, BaselineMethod::none}, 10);
  m.initial_permeability = 3e-3;

  PermeabilityFitOptions o;
  o.model = IndentationModelKind::fe;
  o.fe.geometry.contact_element_um = 1.0;
  o.fe.geometry.sample_radius_um = o.fe.geometry.sample_thickness_um = 40;
  o.fe.time_step = 0.2;
  o.scan_points = o.profile_points = 0;
  o.max_iterations = 3; // the journal, not convergence, is under test
  o.journal = temporary("fe-fit.journal");
  const PermeabilityFitResult first = fit_permeability({c}, m, o);
  const std::size_t solves = first.fe_solves.size();
  ASSERT_GE(solves, 4u);
  EXPECT_EQ(first.resumed_solves, 0u);
  EXPECT_EQ(lines_of(o.journal).size(), solves + 1);

  interrupt(o.journal, 3); // killed while writing the third solve
  o.resume = true;
  const PermeabilityFitResult resumed = fit_permeability({c}, m, o);
  EXPECT_EQ(resumed.resumed_solves, 2u);
  EXPECT_EQ(resumed.fe_solves.size(), solves); // solves 3 … n again, nothing twice
  EXPECT_EQ(resumed.material.initial_permeability, first.material.initial_permeability);

  const PermeabilityFitResult again = fit_permeability({c}, m, o);
  EXPECT_EQ(again.resumed_solves, solves); // a finished fit resumed solves nothing
  EXPECT_EQ(again.material.initial_permeability, first.material.initial_permeability);
}
