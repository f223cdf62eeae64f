// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// Sampled indentation curves made from a model at known parameters, as an instrument records them:
// an approach (the depth may start below zero) or a start in contact under a preload, the ramp,
// the hold and an unloading, preconditioning cycles before them, with Gaussian force and depth
// noise, a force baseline with drift, and a depth signal whose zero may be off the true contact.
// For the bundled data and the tests of the readers and the fit.

#include "inverse/indentation/IndentationCurve.h"

#include <functional>
#include <string>
#include <vector>

namespace jointcal
{
  struct Sampling
  {
    double rate_hz = 10;               // samples per second
    double approach_s = 5;             // samples before contact
    double approach_start_depth_um = 0; // true depth at the first sample (< 0: the tip approaches at a
                                        // constant rate; 0: it rests at the surface)
    double ramp_rate_um_per_s = 0.1;   // 100 nm/s
    double hold_depth_um = 5;
    double hold_s = 180;
    double unload_s = 0;               // unloading at the ramp rate after the hold (elastic: F ∝ d^{3/2})
    double noise = 0.002;              // force noise SD / peak force
    double depth_noise_um = 0;         // depth noise SD
    double baseline_nN = 0;            // force reading at zero load
    double drift_nN_per_s = 0;         // its drift
    double depth_offset_um = 0;        // recorded depth − true depth (the instrument's zero off contact)
    double preload_depth_um = 0;       // > 0: the record starts in contact at this true depth of the ramp
    unsigned int precondition_cycles = 0; // triangular cycles before the record, at the ramp rate, up from its
    double precondition_depth_um = 0;     // first depth by this much (force: the end of the hold's, ∝ depth^{3/2})
    unsigned int seed = 1;
    void validate() const;             // throws InputError naming the option
  };

  // model(t) → force [nN] at t [s] (contact at t = approach_s), for t up to the end of the hold. A
  // preload or preconditioning shifts the record's clock: it starts at 0 with its first sample.
  IndentationCurve synthetic_curve(const std::string &name, const Sampling &s, double indenter_radius_um,
                                   const std::function<double(double)> &model);

  // Writes curves as CSV (time_s, depth_um, force_uN, curve), after comment lines.
  void write_indentation_csv(const std::string &file, const std::vector<IndentationCurve> &curves,
                             const std::vector<std::string> &comments);
  // Writes one curve in the layout of a TriboScan text export: a date line, a blank line,
  // `Number of Points = N`, the tab-separated header `Depth (nm)  Load (µN)  Time (s)` with µ as
  // the Latin-1 byte 0xB5, and the rows separated by blank lines.
  void write_triboscan_export(const std::string &file, const IndentationCurve &curve);
  // Writes one curve as a testing machine's table: a preamble line, the quoted names `Elapsed
  // Time, Disp, Load 1, Load 2` over a quoted units row `Sec, mm, N, g`, compression negative;
  // Load 1 in newtons, Load 2 the same load in grams-force when second_channel, else an
  // unconnected channel reading 0.
  void write_testing_machine_table(const std::string &file, const IndentationCurve &curve, bool second_channel = false);
} // namespace jointcal
