// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// A measured indentation force-relaxation curve in internal units (s, µm, nN), its metadata, and
// its preparation for the fit: compression made positive, the segments of the depth signal
// (preconditioning, approach, loading ramp, hold, unloading; the preconditioning, the unloading and
// what follows it cut), the contact point (extrapolated when the record starts in contact under a
// preload) and baseline force, and the idealised ramp-hold history the models see.

#include "inverse/indentation/ContactPoint.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace jointcal
{
  struct CurveMetadata
  {
    double indenter_radius_um = 25.0;
    double sample_thickness_um = 0.0; // 0: not stated (the closed-form model assumes a half-space)
    // Instrument values when known (they replace the detection): the recorded depth at contact and
    // the force reading at zero load.
    std::optional<double> contact_point_um, baseline_force_nN;
  };

  // How the contact point and the baseline force are found when the metadata do not give them.
  enum class ContactPointMethod
  {
    detect, // from the force: baseline of the approach, departure for good, Hertzian onset (ContactPoint.h)
    depth   // the recorded depth's own zero
  };
  enum class BaselineMethod
  {
    approach, // the approach's baseline at contact (detect), or the mean force before depth 0 (depth)
    none      // the force as recorded
  };

  // The sign of compression in the record (testing machines often record it negative).
  enum class CompressionSign
  {
    detect,   // from the data: depth and force at the largest force excursion, against the first sample
    positive, // as recorded
    negative  // depth and force both reversed
  };

  struct CurveCorrections
  {
    ContactPointMethod contact_point = ContactPointMethod::detect;
    BaselineMethod baseline = BaselineMethod::approach;
    CompressionSign compression = CompressionSign::detect;
  };

  // Where a prepared curve's contact point and baseline came from.
  enum class ContactSource
  {
    recorded_depth_zero,
    detected,
    metadata
  };
  enum class BaselineSource
  {
    none,
    detected,      // the Hertzian onset fit's (ContactPoint.h)
    approach_mean, // the mean force before the recorded depth's zero
    metadata
  };
  std::string to_string(ContactSource s);
  std::string to_string(BaselineSource s);

  // A run of samples [begin, end) of one kind, with its start and end times [s].
  struct Segment
  {
    std::size_t begin = 0, end = 0;
    double start_s = 0, end_s = 0;
    std::size_t samples() const { return end - begin; }
  };

  struct CurveSegments
  {
    Segment approach, ramp, hold, unloading; // unloading: as recorded, before the cut
    Segment preconditioning;                  // before the indentation, cut (indices of the record)
    bool unloading_found() const { return unloading.samples() > 0; }
  };

  // What prepare_curve() found and did to a curve, for the report.
  struct CurvePreparation
  {
    CurveSegments segments;
    std::optional<ContactPointEstimate> contact_estimate; // when detected from the force
    ContactSource contact_source = ContactSource::recorded_depth_zero;
    BaselineSource baseline_source = BaselineSource::none;
    int depth_sign = 1, force_sign = 1; // −1: the record's compression was negative, reversed
    bool starts_in_contact = false;     // no approach: the record begins under a preload
    double contact_shift_um = 0;  // subtracted from the recorded depth (the contact point)
    double baseline_nN = 0;       // subtracted from the recorded force
    std::vector<std::string> notes;
    std::vector<double> recorded_time_s, recorded_depth_um, recorded_force_nN; // before any cut (compression positive)
  };

  struct IndentationCurve
  {
    std::string name;   // the `curve` column's value, or the file name
    std::string source; // the file it came from
    std::string format; // CSV, tab-separated text, TriboScan text export, synthetic, ...
    std::vector<double> time_s, depth_um, force_nN;
    std::vector<std::size_t> line; // source line of each sample
    CurveMetadata metadata;

    // Found by prepare_curve():
    CurvePreparation prepared;
    std::size_t contact = 0; // first sample in contact (depth > 0)
    std::size_t peak = 0;    // end of the ramp: the sample nearest the idealised ramp's end
    double contact_time_s = 0, peak_time_s = 0, peak_depth_um = 0, ramp_rate_um_per_s = 0;
    double peak_force_nN = 0;  // the measured force at the end of the ramp
    std::size_t hold_samples() const { return time_s.size() - peak - 1; }
    std::size_t fitted_samples() const { return time_s.size() - contact; }
  };

  // Finds the segments and cuts the unloading, applies the metadata or finds the contact point and
  // baseline, then derives the ramp-hold history. Throws InputError "FILE:LINE: curve 'C': ..." for
  // a curve without contact, ramp or a hold of at least min_hold_samples samples.
  void prepare_curve(IndentationCurve &curve, const CurveCorrections &corrections, std::size_t min_hold_samples);

  // The same prepared curve with its contact point moved deeper by depth_um and its baseline raised
  // by force_nN (the ramp-hold history derived again): for the effect of their uncertainty on a fit.
  IndentationCurve with_contact_moved(const IndentationCurve &curve, double depth_um, double force_nN = 0);
} // namespace jointcal
