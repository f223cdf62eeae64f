// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#include "forward/io/InputIdentity.h"

#include "forward/io/RunRecord.h"

namespace jointcal
{
  nlohmann::json identity(const MaterialParameters &m)
  {
    return {{"shear_modulus_kPa", m.shear_modulus},
            {"lame_lambda_kPa", m.lame_lambda},
            {"initial_solid_fraction", m.initial_solid_fraction},
            {"initial_permeability_um2", m.initial_permeability},
            {"fluid_viscosity_kPa_s", m.fluid_viscosity},
            {"permeability_exponent", m.permeability_exponent}};
  }

  nlohmann::json identity(const GrowthParameters &g)
  {
    nlohmann::json j = {{"law", word(growth_laws(), g.law)},
            {"biological_rate_per_s", g.biological_rate},
            {"mechanical_rate", g.mechanical_rate},
            {"consistent_volume", g.consistent_volume},
            {"mechanical_exponent", g.mechanical_exponent},
            {"stimulus_reference", g.stimulus_reference},
            {"biological_profile", g.biological_profile},
            {"joint_length_um", g.joint_length},
            {"cap_radius_um", g.cap_radius},
            {"treated_mechanosensitivity", g.treated_mechanosensitivity}};
    if (g.field) // the field's samples, by content
      j["biological_field"] = g.biological_field.empty() ? g.field->source() : hash_or_none(g.biological_field);
    return j;
  }

  nlohmann::json identity(const SolverParameters &s)
  {
    return {{"time_step_s", s.time_step},
            {"adaptive_time_step", s.adaptive_time_step},
            {"min_time_step_s", s.min_time_step},
            {"max_time_step_s", s.max_time_step},
            {"step_growth_factor", s.step_growth_factor},
            {"easy_iterations", s.easy_iterations},
            {"extrapolate", s.extrapolate},
            {"max_cutbacks", s.max_cutbacks},
            {"max_newton_iterations", s.max_newton_iterations},
            {"residual_tolerance", s.residual_tolerance},
            {"max_line_search_halvings", s.max_line_search_halvings},
            {"residual_line_search", s.residual_line_search},
            {"reuse_factorisation", s.reuse_factorisation},
            {"max_contraction", s.max_contraction},
            {"anderson_depth", s.anderson_depth},
            {"krylov_iterations", s.krylov_iterations},
            {"krylov_tolerance", s.krylov_tolerance},
            {"quadrature_order", s.quadrature_order},
            {"displacement_degree", s.displacement_degree}};
  }

  nlohmann::json identity(const HumerusCycleParameters &p)
  {
    const auto patch = [](const ContactPatch &c) {
      return nlohmann::json{{"polar_deg", {c.polar_start_deg, c.polar_end_deg}},
                            {"azimuth_deg", {c.azimuth_start_deg, c.azimuth_end_deg}},
                            {"angular_radius_rad", c.angular_radius}};
    };
    nlohmann::json vertices = nlohmann::json::array();
    for (const auto &v : p.vertices)
      vertices.push_back({v[0], v[1], v[2]});
    return {{"mesh", p.mesh.empty() ? std::string("(idealised humerus)") : "FNV-1a " + file_hash(p.mesh)},
            {"grid_scale", p.grid_scale},
            {"drainage", word(humerus_drainages(), p.drainage)},
            {"cycles", p.cycles},
            {"load_end_s", p.load_end_s},
            {"time_step_s", p.time_step_s},
            {"unload_steps", p.unload_steps},
            {"q_max_kPa", p.loading.q_max_kPa},
            {"q_min_kPa", p.loading.q_min_kPa},
            {"radius_patch", patch(p.loading.radius_patch)},
            {"ulna_patch", patch(p.loading.ulna_patch)},
            {"ulna_intensity_ratio", p.loading.ulna_intensity_ratio},
            {"tendon", {{"peak_kPa", p.loading.tendon.peak_kPa},
                        {"azimuth_deg", p.loading.tendon.azimuth_deg},
                        {"height_um", p.loading.tendon.height_um},
                        {"angular_radius_rad", p.loading.tendon.angular_radius},
                        {"half_height_um", p.loading.tendon.half_height_um}}},
            {"supports", word(humerus_supports(), p.supports)},
            {"support_offset_um", p.support_offset_um},
            {"moved_vertices", vertices}};
  }

  nlohmann::json identity(const IndentationFeOptions &o)
  {
    const auto &g = o.geometry;
    return {{"sample_radius_um", g.sample_radius_um},
            {"sample_thickness_um", g.sample_thickness_um},
            {"contact_element_um", g.contact_element_um},
            {"grading", g.grading},
            {"time_step_s", o.time_step},
            {"max_time_step_s", o.max_time_step},
            {"ramp_outputs", o.ramp_outputs},
            {"hold_outputs", o.hold_outputs},
            {"contact_penalty", o.contact_penalty}};
  }

  std::string hash_or_none(const std::string &file) { return file.empty() ? "(none)" : "FNV-1a " + file_hash(file); }

  namespace
  {
    std::string shown(const nlohmann::json &v)
    {
      if (v.is_null())
        return "absent";
      const std::string text = v.dump();
      return text.size() > 60 ? text.substr(0, 57) + "..." : text;
    }

    std::string difference(const nlohmann::json &a, const nlohmann::json &b, const std::string &path)
    {
      if (a.is_object() && b.is_object())
        {
          for (const auto &[key, value] : a.items())
            {
              const std::string d =
                difference(value, b.contains(key) ? b.at(key) : nlohmann::json(), path.empty() ? key : path + "." + key);
              if (!d.empty())
                return d;
            }
          for (const auto &[key, value] : b.items())
            if (!a.contains(key))
              return (path.empty() ? key : path + "." + key) + " is absent in the journal, " + shown(value) + " now";
          return {};
        }
      if (a.is_array() && b.is_array() && a.size() == b.size())
        {
          for (std::size_t i = 0; i < a.size(); ++i)
            {
              const std::string d = difference(a[i], b[i], path + "[" + std::to_string(i) + "]");
              if (!d.empty())
                return d;
            }
          return {};
        }
      if (a == b)
        return {};
      return (path.empty() ? std::string("the inputs") : path) + " is " + shown(a) + " in the journal, " + shown(b) + " now";
    }
  } // namespace

  std::string first_difference(const nlohmann::json &journal, const nlohmann::json &now)
  {
    return difference(journal, now, "");
  }
} // namespace jointcal
