// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// The joint loading of the humerus scene (docs/model.md (M25)–(M28)): two contact patches that sweep along
// great circles of the head, pressing with an intensity between q_max and q_min. Every value can be
// set in a .prm file (section `Loading`); each has the range that anatomy allows, with its reason,
// which bounds it as a free parameter of a fit (a forward run may go beyond it, e.g. to test the
// solver at extreme loads).
// Angles are in the mesh's FE frame: polar angle φ from +z (distal), azimuth θ from +x. The radius
// side (lateral: +y of the aligned frame of docs/morphometrics.md (Frame), which is the FE frame turned 180°
// about z) lies at θ = 180°…360°, the ulna side (medial) at θ = 0°…180°.

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <utility>
#include <vector>

namespace jointcal
{
  struct ContactPatch
  {
    double polar_start_deg, polar_end_deg;     // φ from +z
    double azimuth_start_deg, azimuth_end_deg; // θ from +x
    double angular_radius;                     // ρ [rad]
  };

  // A tendon's pull on the distal shaft (a traction patch): T = τ(t) g(X) e_z, pulling distally
  // (towards the forearm, where the muscles that originate on the epicondyles insert), with
  // τ(t) = τ_peak (1 − cos 2πNt/T)/2 (none at extension, τ_peak at peak flexion) and the profile
  // g = cos(π d/2) for d = √((Δθ/ρ)² + (Δz/h)²) < 1 about the patch centre (θ, z).
  struct TractionPatch
  {
    double peak_kPa;       // τ_peak >= 0 (0: no pull)
    double azimuth_deg;    // θ of the centre, FE frame
    double height_um;      // z of the centre (reference, final µm)
    double angular_radius; // ρ [rad]: the half width in azimuth
    double half_height_um; // h [µm]
  };

  struct HumerusLoading
  {
    double q_max_kPa = -10, q_min_kPa = -20; // q(t) between them; q_min at peak flexion
    ContactPatch radius_patch{60, 100, 195, 190, 0.4};
    ContactPatch ulna_patch{45, 55, 95, 120, 0.1};
    double ulna_intensity_ratio = 1;          // the ulna patch presses with this times q(t), the radius patch with q(t)
    TractionPatch tendon{0, 270, -100, 0.5, 100}; // none by default

    // The section `Loading` with `defaults` as its defaults.
    static void declare(dealii::ParameterHandler &prm, const HumerusLoading &defaults);
    static void declare(dealii::ParameterHandler &prm) { declare(prm, HumerusLoading()); }
    void parse(dealii::ParameterHandler &prm);
    // A loading the scene can apply: q <= 0 (a contact presses), finite angles, angular radii in
    // (0, π/2], a ratio and a tendon's pull >= 0, a half height > 0; InputError naming the parameter.
    void validate() const;
  };

  // One load parameter: its name (as fits and sensitivity ranges write it), its entry in the .prm
  // section `Loading` (with its unit), the range anatomy allows and why, and where it is held:
  // either one stored value, or a patch whose whole path it moves in azimuth (its value the path's
  // mid azimuth (start + end)/2; setting it shifts start and end alike, keeping the sweep). A path
  // parameter has no .prm entry of its own: it is its patch's two azimuth entries.
  struct LoadParameter
  {
    enum class Kind
    {
      angle,          // [deg]
      angular_radius, // [rad], in (0, π/2]
      pressure,       // [kPa], <= 0
      ratio,          // [-], >= 0
      traction,       // [kPa], >= 0
      height,         // [µm], a z coordinate
      size            // [µm], > 0
    };
    std::string name, entry;
    Kind kind;
    double lower, upper;
    std::string reason;
    double &(*value)(HumerusLoading &) = nullptr;      // the stored value; null for a path parameter
    ContactPatch &(*path)(HumerusLoading &) = nullptr; // the patch a path parameter moves

    bool in_file() const { return value != nullptr; }
    const char *unit() const;
    double of(const HumerusLoading &l) const;
    void set(HumerusLoading &l, double v) const;
    // The values anatomy allows at loading l: [lower, upper]; for a path parameter, the mid
    // azimuths that keep both ends of l's sweep within [lower, upper].
    std::pair<double, double> range(const HumerusLoading &l) const;
  };
  const std::vector<LoadParameter> &load_parameters();
  // The parameter of that name; InputError listing the names when there is none.
  const LoadParameter &load_parameter(const std::string &name);
  // The values of the stored (.prm) parameters in that order: a loading's identity, e.g. in journal keys.
  std::vector<double> loading_values(const HumerusLoading &l);
  // InputError "load parameter 'NAME' = V is outside its range [LO, HI]: REASON" unless v lies in
  // p.range(at).
  void check_within_anatomy(const LoadParameter &p, double v, const HumerusLoading &at = HumerusLoading());
} // namespace jointcal
