// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The contact point of a sphere-indentation curve, found from the force (the depth signal's own
// zero is where the instrument put it, often far from contact):
// 1. the baseline of the approach (the samples before a first, Hertzian estimate of the contact):
//    its mean, its drift (a line's slope, reported) and a robust noise estimate (1.4826 × the
//    median absolute deviation from that line);
// 2. the departure: the depth after which the force stays more than 3 noise SDs above the
//    baseline at contact (a diagnostic);
// 3. the Hertzian onset F − baseline = b + A ⟨d − d0⟩^{3/2} fitted by least squares to the
//    samples around contact and the ramp up to 30 % of its force rise: d0 is the contact point,
//    with a 95 % interval from the fit's covariance (the local offset b included; independent
//    noise assumed). Without approach samples (fewer than 10) the baseline is b alone.
// A record that starts in contact under a preload (the force rises with the depth from its first
// samples) has neither approach nor onset to see: its contact point is extrapolated before the
// first depth by the Hertzian onset fitted with the force as recorded (b = 0, the load cell's zero)
// up to 80 % of the ramp's force rise; its uncertainty adds the shift of d0 when that window is
// halved (a bound on the bias of the shape) to the statistical half-width.

#include <cstddef>
#include <string>
#include <vector>

namespace jointcal
{
  struct ContactPointEstimate
  {
    double depth_um = 0;                  // d0, in the recorded depth
    double uncertainty_um = 0;            // 95 % half-width of d0
    double departure_depth_um = 0;        // where the force leaves the baseline for good (step 2)
    double baseline_nN = 0;               // the baseline at contact (approach mean + the onset's offset b)
    double baseline_uncertainty_nN = 0;   // 95 % half-width of the baseline
    double correlation = 0;               // of d0 and the baseline in the onset fit
    double baseline_slope_nN_per_s = 0;   // its drift over the approach
    double baseline_slope_uncertainty_nN_per_s = 0; // 95 % half-width of that drift
    double noise_nN = 0;                  // robust SD of the approach force about the baseline
    double onset_coefficient = 0;         // A [nN/µm^1.5]
    double onset_rms_nN = 0;              // RMS residual of the onset fit
    std::size_t approach_samples = 0;     // used for the baseline (0: none; the baseline is then 0)
    std::size_t onset_samples = 0;        // used for the onset fit
    bool starts_in_contact = false;       // a preload at the first sample: d0 lies before the record
  };

  // From the samples [0, ramp_end) (approach and loading ramp, depth increasing); throws InputError
  // "<at>contact point: ..." when the force does not rise or the onset cannot be fitted.
  ContactPointEstimate detect_contact_point(const std::vector<double> &time_s, const std::vector<double> &depth_um,
                                            const std::vector<double> &force_nN, std::size_t ramp_end,
                                            const std::string &at);
} // namespace jointcal
