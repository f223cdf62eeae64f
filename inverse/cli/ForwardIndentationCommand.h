// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// `jointcal forward indentation`: one ramp-hold indentation curve at given parameters, sampled
// like an instrument (approach, unloading, noise, baseline drift, depth offset) and written as the
// project CSV, a TriboScan text export or a testing machine's table (the generator of the bundled
// data), and on request an
// HDF5 result (the run record, the generator settings, the curve).

#include "forward/MaterialParameters.h"
#include "forward/indentation/IndentationModel.h"
#include "inverse/indentation/SyntheticCurve.h"

#include <CLI/CLI.hpp>

#include <string>

namespace jointcal
{
  // How a synthetic curve is written: the project CSV, a TriboScan text export, or a testing machine's table.
  enum class CurveFormat
  {
    csv,
    triboscan,
    testing_machine
  };
  inline const Words<CurveFormat> &curve_formats()
  {
    static const Words<CurveFormat> words{
      {"csv", CurveFormat::csv}, {"triboscan", CurveFormat::triboscan}, {"testing-machine", CurveFormat::testing_machine}};
    return words;
  }

  struct ForwardIndentationSettings
  {
    IndentationModelKind model = IndentationModelKind::closed_form; // the fidelity level
    std::string solid = "poroelastic";  // --model, one solid
    PronySeries prony;                  // of a viscous solid
    std::string csv, name = "A";
    CurveFormat format = CurveFormat::csv;
    std::string result; // HDF5 result of the run (empty: none)
    MaterialParameters material;
    Sampling sampling;
    double radius = 25;
    double baseline_uN = 0, drift_uN_per_s = 0; // into sampling [nN]
    IndentationFeOptions fe;
  };

  int run_forward_indentation(ForwardIndentationSettings s);
  void add_forward_indentation_command(CLI::App &forward, int &status);
} // namespace jointcal
