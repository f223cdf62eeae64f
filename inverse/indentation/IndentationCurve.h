#pragma once
// A measured indentation force-relaxation curve in internal units (s, µm, nN), its metadata and
// the ramp and hold found from its depth signal.

#include <cstddef>
#include <string>
#include <vector>

namespace jointcal
{
  struct CurveMetadata
  {
    double indenter_radius_um = 25.0;
    double sample_thickness_um = 0.0; // 0: not stated (the closed-form model assumes a half-space)
    // Instrument values when known; subtracted from the depth and force signals.
    double contact_point_um = 0.0;
    double baseline_force_nN = 0.0;
  };

  // Corrections applied on request when the instrument's values are not known.
  struct CurveCorrections
  {
    bool baseline_offset = false; // subtract the mean force of the samples before contact
    bool contact_point = false;   // move depth 0 to where the force starts to rise
  };

  struct IndentationCurve
  {
    std::string name;   // the `curve` column's value, or the file name
    std::string source; // the file it came from
    std::vector<double> time_s, depth_um, force_nN;
    std::vector<std::size_t> line; // source line of each sample
    CurveMetadata metadata;

    // Found by find_ramp_and_hold():
    std::size_t contact = 0; // first sample in contact (depth > 0)
    std::size_t peak = 0;    // end of the ramp: first sample at the hold depth
    double contact_time_s = 0, peak_time_s = 0, peak_depth_um = 0, ramp_rate_um_per_s = 0;
    double peak_force_nN = 0;  // the measured force at the end of the ramp
    std::size_t hold_samples() const { return time_s.size() - peak - 1; }
    std::size_t fitted_samples() const { return time_s.size() - contact; }
  };

  // Applies the metadata and the requested corrections, then locates contact, ramp end and hold.
  // Throws InputError "FILE:LINE: ..." for a curve without contact or without a hold of at least
  // min_hold_samples samples.
  void find_ramp_and_hold(IndentationCurve &curve, const CurveCorrections &corrections,
                          std::size_t min_hold_samples);
} // namespace jointcal
