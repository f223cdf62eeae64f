// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 the jointcal developers
#pragma once
// docs/model.md, Scene: humerus flexion–extension cycle. Two contact patches (radius
// side and ulna side) sweep along great circles of the head and press with an intensity that
// doubles at peak flexion; statically determinate supports at the flat proximal cut let the
// shaft grow outwards freely; drained shaft and head over an undrained bottom (or a variant).
//
// Supports (docs/model.md (M24)): u_z = 0 on the bottom face and, by default, the in-plane rigid
// motions removed on average over it (`averaged`: the patches' net lateral load is a uniform
// traction on the face). `pinned` is the earlier rule: u_x = u_y = 0 at the bottom vertex on the
// axis and u_x = 0 at one more, which puts that load through one vertex (a singular pore pressure
// in the undrained bottom, kept to show the difference).

#include "forward/Scene.h"
#include "forward/Words.h"
#include "forward/humerus/HumerusLoading.h"

#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace jointcal
{
  namespace humerus_boundary
  {
    constexpr dealii::types::boundary_id bottom = 0, shaft = 1, head = 2; // bottom: the proximal cut
  }

  enum class HumerusSupports
  {
    averaged,
    pinned
  };
  inline const Words<HumerusSupports> &humerus_supports()
  {
    static const Words<HumerusSupports> words{{"averaged", HumerusSupports::averaged}, {"pinned", HumerusSupports::pinned}};
    return words;
  }

  // The faces with p = 0.
  enum class HumerusDrainage
  {
    shaft_and_head, // over an undrained bottom (the default)
    everywhere,
    bottom
  };
  inline const Words<HumerusDrainage> &humerus_drainages()
  {
    static const Words<HumerusDrainage> words{{"shaft and head", HumerusDrainage::shaft_and_head},
                                              {"everywhere", HumerusDrainage::everywhere},
                                              {"bottom", HumerusDrainage::bottom}};
    return words;
  }

  struct HumerusCycleParameters
  {
    std::string mesh;                 // Abaqus .inp in µm; empty: the idealised humerus (in final µm)
    double grid_scale = 2.5;          // coordinates × this (the real mesh only)
    HumerusDrainage drainage = HumerusDrainage::shaft_and_head;
    unsigned int cycles = 1;          // N within the loading time
    double load_end_s = 1.0;          // T
    double time_step_s = 0.01;
    unsigned int unload_steps = 1;    // no-load steps after T
    HumerusLoading loading;           // the contact patches and q(t); a .prm's section Loading
    HumerusSupports supports = HumerusSupports::averaged;
    double support_offset_um = 20;    // pinned: the anti-rotation vertex is at least this far (unscaled) from the axis
    std::vector<dealii::Point<3>> vertices; // non-empty: the mesh's vertices moved here (a grown shape) [µm]

    void validate() const;            // throws InputError naming the parameter
  };

  class HumerusCycleScene : public Scene<3>
  {
  public:
    explicit HumerusCycleScene(const HumerusCycleParameters &p);

    std::string name() const override { return "humerus cycle"; }
    void make_mesh(dealii::Triangulation<3> &tria) const override;
    void constrain(const dealii::DoFHandler<3> &dof, double t, dealii::AffineConstraints<double> &c) const override;
    bool is_loaded(dealii::types::boundary_id b) const override { return b != humerus_boundary::bottom; }
    dealii::Tensor<1, 3> traction(const dealii::Point<3> &X, const dealii::Tensor<1, 3> &N, dealii::types::boundary_id,
                                  double t) const override;
    double end_time() const override;
    std::vector<double> output_times() const override;
    // No growth in the first (load application) step nor in the no-load steps.
    bool growth_active(double t_begin, double t_end) const override;

    // q(t) [kPa], and the patch centre (unit vector) at time t.
    double intensity(double t) const;
    // The tendon's pull τ(t) [kPa] and its profile g(X) (HumerusLoading.h).
    double tendon_traction(double t) const;
    double tendon_profile(const dealii::Point<3> &X) const;
    dealii::Tensor<1, 3> patch_centre(const ContactPatch &patch, double t) const;
    // The two vertices of the `pinned` supports (reference positions, µm): the bottom vertex nearest
    // the axis (u_x = u_y = 0) and the one that stops the rotation about z (u_x = 0).
    std::pair<dealii::Point<3>, dealii::Point<3>> support_vertices(const dealii::Triangulation<3> &tria) const;

  private:
    HumerusCycleParameters p_;
  };
} // namespace jointcal
