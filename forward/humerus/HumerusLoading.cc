// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/humerus/HumerusLoading.h"

#include "forward/ParameterFile.h"

#include <cmath>
#include <sstream>

namespace jointcal
{
  namespace
  {
    const std::string radius_side = "the radial head articulates on the lateral (radius) half of the distal humerus, "
                                    "azimuth 180-360 deg in the FE frame";
    const std::string ulna_side = "the ulna articulates on the medial half of the distal humerus, azimuth 0-180 deg "
                                  "in the FE frame";
    const std::string joint_surface = "a patch presses on the articular surface: the distal cap (polar angle up to "
                                      "90 deg) and the rim just below it, not the shaft";
    const std::string contact_size = "one articulation's contact: wider than a point (0.02 rad, 2 um on the 100 um "
                                     "cap), at most 0.8 rad (46 deg), less than the condyle it sits on";
    const std::string pressure = "a contact presses (q <= 0) with at most 100 kPa, five times the scene's peak of "
                                 "20 kPa; no measurement of the larval elbow bounds it closer";
    const std::string share = "the ulna's contact pressure relative to the radius's: from no ulna contact to four "
                              "times the radius's; no measurement of the larval elbow bounds it closer";
    const std::string pull = "a tendon pulls (>= 0) with at most 100 kPa, five times the contacts' peak";
    const std::string origin = "the muscles of the forearm originate on the epicondyles, anywhere around the "
                               "distal humerus";
    const std::string epicondyles = "the epicondyles lie on the distal shaft: below the cap's centre (z = 0) and "
                                    "within two cap radii of it (final um)";
    const std::string origin_width = "a muscle origin: at least 0.05 rad wide, at most 1.5 rad (86 deg) either side";
    const std::string origin_height = "a muscle origin: 10 to 250 um (one cap radius) either side of its centre";
  } // namespace

  const char *LoadParameter::unit() const
  {
    switch (kind)
      {
        case Kind::angle: return "deg";
        case Kind::angular_radius: return "rad";
        case Kind::ratio: return "1";
        case Kind::height:
        case Kind::size: return "um";
        case Kind::pressure:
        case Kind::traction: break;
      }
    return "kPa";
  }

  const std::vector<LoadParameter> &load_parameters()
  {
    static const std::vector<LoadParameter> parameters{
      {"radius_polar_start", "radius polar start [deg]", LoadParameter::Kind::angle, 0, 120, joint_surface,
       [](HumerusLoading &l) -> double & { return l.radius_patch.polar_start_deg; }},
      {"radius_polar_end", "radius polar end [deg]", LoadParameter::Kind::angle, 0, 120, joint_surface,
       [](HumerusLoading &l) -> double & { return l.radius_patch.polar_end_deg; }},
      {"radius_azimuth_start", "radius azimuth start [deg]", LoadParameter::Kind::angle, 180, 360, radius_side,
       [](HumerusLoading &l) -> double & { return l.radius_patch.azimuth_start_deg; }},
      {"radius_azimuth_end", "radius azimuth end [deg]", LoadParameter::Kind::angle, 180, 360, radius_side,
       [](HumerusLoading &l) -> double & { return l.radius_patch.azimuth_end_deg; }},
      {"radius_patch_radius", "radius angular radius [rad]", LoadParameter::Kind::angular_radius, 0.02, 0.8, contact_size,
       [](HumerusLoading &l) -> double & { return l.radius_patch.angular_radius; }},
      {"ulna_polar_start", "ulna polar start [deg]", LoadParameter::Kind::angle, 0, 120, joint_surface,
       [](HumerusLoading &l) -> double & { return l.ulna_patch.polar_start_deg; }},
      {"ulna_polar_end", "ulna polar end [deg]", LoadParameter::Kind::angle, 0, 120, joint_surface,
       [](HumerusLoading &l) -> double & { return l.ulna_patch.polar_end_deg; }},
      {"ulna_azimuth_start", "ulna azimuth start [deg]", LoadParameter::Kind::angle, 0, 180, ulna_side,
       [](HumerusLoading &l) -> double & { return l.ulna_patch.azimuth_start_deg; }},
      {"ulna_azimuth_end", "ulna azimuth end [deg]", LoadParameter::Kind::angle, 0, 180, ulna_side,
       [](HumerusLoading &l) -> double & { return l.ulna_patch.azimuth_end_deg; }},
      {"ulna_patch_radius", "ulna angular radius [rad]", LoadParameter::Kind::angular_radius, 0.02, 0.8, contact_size,
       [](HumerusLoading &l) -> double & { return l.ulna_patch.angular_radius; }},
      {"radius_azimuth", "", LoadParameter::Kind::angle, 180, 360, radius_side, nullptr,
       [](HumerusLoading &l) -> ContactPatch & { return l.radius_patch; }},
      {"ulna_azimuth", "", LoadParameter::Kind::angle, 0, 180, ulna_side, nullptr,
       [](HumerusLoading &l) -> ContactPatch & { return l.ulna_patch; }},
      {"q_max", "q max [kPa]", LoadParameter::Kind::pressure, -100, 0, pressure, [](HumerusLoading &l) -> double & { return l.q_max_kPa; }},
      {"q_min", "q min [kPa]", LoadParameter::Kind::pressure, -100, 0, pressure, [](HumerusLoading &l) -> double & { return l.q_min_kPa; }},
      {"ulna_intensity_ratio", "ulna intensity ratio", LoadParameter::Kind::ratio, 0, 4, share,
       [](HumerusLoading &l) -> double & { return l.ulna_intensity_ratio; }},
      {"tendon_traction", "tendon peak traction [kPa]", LoadParameter::Kind::traction, 0, 100, pull,
       [](HumerusLoading &l) -> double & { return l.tendon.peak_kPa; }},
      {"tendon_azimuth", "tendon azimuth [deg]", LoadParameter::Kind::angle, 0, 360, origin,
       [](HumerusLoading &l) -> double & { return l.tendon.azimuth_deg; }},
      {"tendon_height", "tendon height [um]", LoadParameter::Kind::height, -500, 0, epicondyles,
       [](HumerusLoading &l) -> double & { return l.tendon.height_um; }},
      {"tendon_patch_radius", "tendon angular radius [rad]", LoadParameter::Kind::angular_radius, 0.05, 1.5,
       origin_width, [](HumerusLoading &l) -> double & { return l.tendon.angular_radius; }},
      {"tendon_patch_height", "tendon half height [um]", LoadParameter::Kind::size, 10, 250, origin_height,
       [](HumerusLoading &l) -> double & { return l.tendon.half_height_um; }}};
    return parameters;
  }

  double LoadParameter::of(const HumerusLoading &l) const
  {
    HumerusLoading &held = const_cast<HumerusLoading &>(l); // read only
    if (value)
      return value(held);
    const ContactPatch &p = path(held);
    return 0.5 * (p.azimuth_start_deg + p.azimuth_end_deg);
  }

  void LoadParameter::set(HumerusLoading &l, const double v) const
  {
    if (value)
      {
        value(l) = v;
        return;
      }
    ContactPatch &p = path(l);
    const double shift = v - of(l); // the whole path, its sweep kept
    p.azimuth_start_deg += shift, p.azimuth_end_deg += shift;
  }

  const LoadParameter &load_parameter(const std::string &name)
  {
    std::string known;
    for (const auto &p : load_parameters())
      {
        if (p.name == name)
          return p;
        known += (known.empty() ? "" : ", ") + p.name;
      }
    throw InputError("unknown load parameter '" + name + "' (known: " + known + ")");
  }

  std::vector<double> loading_values(const HumerusLoading &l)
  {
    std::vector<double> v;
    for (const auto &p : load_parameters())
      if (p.in_file())
        v.push_back(p.of(l));
    return v;
  }

  std::pair<double, double> LoadParameter::range(const HumerusLoading &l) const
  {
    if (value)
      return {lower, upper};
    const ContactPatch &p = path(const_cast<HumerusLoading &>(l));
    const double half_sweep = 0.5 * std::abs(p.azimuth_start_deg - p.azimuth_end_deg);
    return {lower + half_sweep, upper - half_sweep};
  }

  void check_within_anatomy(const LoadParameter &p, const double v, const HumerusLoading &at)
  {
    const auto [lower, upper] = p.range(at);
    if (v >= lower && v <= upper)
      return;
    std::ostringstream s;
    s << "load parameter '" << p.name << "' = " << v << " is outside its range [" << lower << ", " << upper
      << "]: " << p.reason;
    if (!p.in_file())
      s << " (the path's mid azimuth: both its ends, " << p.upper - upper << " deg either side, stay within it)";
    throw InputError(s.str());
  }

  void HumerusLoading::validate() const
  {
    for (const auto &p : load_parameters())
      {
        if (!p.in_file()) // a path parameter: checked through its patch's azimuths
          continue;
        const double v = p.of(*this);
        std::string rule;
        if (!std::isfinite(v))
          rule = "must be finite";
        else if (p.kind == LoadParameter::Kind::pressure && v > 0)
          rule = "must be compressive (<= 0 kPa)";
        else if (p.kind == LoadParameter::Kind::angular_radius && !(v > 0 && v <= M_PI / 2))
          rule = "must lie in (0, pi/2]";
        else if ((p.kind == LoadParameter::Kind::ratio || p.kind == LoadParameter::Kind::traction) && v < 0)
          rule = "must not be negative";
        else if (p.kind == LoadParameter::Kind::size && !(v > 0))
          rule = "must be positive";
        if (!rule.empty())
          {
            std::ostringstream s;
            s << "parameter 'Loading/" << p.entry << "' = " << v << " " << rule;
            throw InputError(s.str());
          }
      }
  }
} // namespace jointcal
