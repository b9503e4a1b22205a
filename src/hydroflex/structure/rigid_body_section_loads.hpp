/// @file
/// Sectional loads of a rigid hull by force summation (issue 10 item 5; docs/theory/structure.md
/// §8): at each cut x_c, the internal force and moment (sign convention of sectional_loads.hpp:
/// on the aft part's +x face; vertical bending M_y > 0 is **hogging**, < 0 sagging) from
///
///   loads on each mass element e:  −m_e g ê_z − m_e a(x_e),  −I_e α   (gravity and inertia)
///   loads on each wetted panel:     the pressure force and moment (e.g. NonlinearFroudeKrylov)
///
/// summed over the part aft of the cut (section_loads_by_force_summation). For a body in dynamic
/// equilibrium (the accelerations solved from the same loads) this equals minus the sum over the
/// part forward of the cut, i.e. the "inertia and gravity of the mass forward of the cut minus the
/// pressure forces on it" of the issue.
///
/// Rigid-body kinematics to first order in the motions (the weakly nonlinear model keeps the
/// pressure nonlinear, not the inertia): a(x) = ξ̈_T + ξ̈_R × (x − x_origin) with x the posed position;
/// the centripetal term ω × (ω × r) is dropped. The mass elements are placed by `pose` (gravity
/// stays vertical, so the weight's lever arms follow the pitch). A load is on the aft side when its
/// point (element centre of gravity, wetted-panel centroid) has x < x_c: a panel straddling a cut
/// is given whole to one side, an O(panel length) error in the shear that a mesh with panel edges at
/// the cuts avoids. Moments are about (x_c, 0, reference_z): the neutral axis height.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "hydroflex/geometry/hull_mesh.hpp"
#include "hydroflex/geometry/mass_distribution.hpp"
#include "hydroflex/structure/sectional_loads.hpp"

namespace hydroflex::structure {

/// Rigid-body state needed for the inertia loads: the pose (RigidTransform::from_motions of the
/// motions) and the accelerations ξ̈1…ξ̈6 about the ship-frame origin.
struct RigidBodyAcceleration {
  geometry::RigidTransform pose;         ///< identity: the hull at rest
  std::array<double, 6> acceleration{};  ///< m/s², rad/s²
};

/// Cut positions and the height of the moment reference (neutral axis), ship frame.
struct SectionCuts {
  std::vector<double> x;     ///< m
  double reference_z = 0.0;  ///< m
};

/// Sectional loads at every cut (one per SectionCuts::x). `pressure_loads` are the external
/// pressure loads in the ship frame; gravity `gravity` acts along −z.
class RigidBodySectionLoads {
 public:
  RigidBodySectionLoads(geometry::MassDistribution masses, SectionCuts cuts, double gravity = core::kGravity);
  /// Loads at the cuts into `out` (resized to the number of cuts); its buffers are reused. const.
  void compute(const RigidBodyAcceleration& state, std::span<const PointLoad> pressure_loads,
               std::vector<SectionLoads>& out) const;
  [[nodiscard]] std::vector<SectionLoads> compute(const RigidBodyAcceleration& state,
                                                  std::span<const PointLoad> pressure_loads) const;
  /// Gravity and inertia loads of the mass elements (appended to `loads`).
  void append_mass_loads(const RigidBodyAcceleration& state, std::vector<PointLoad>& loads) const;
  [[nodiscard]] const SectionCuts& cuts() const { return cuts_; }
  [[nodiscard]] const geometry::MassDistribution& masses() const { return masses_; }

 private:
  geometry::MassDistribution masses_;
  SectionCuts cuts_;
  double gravity_;
  mutable std::vector<PointLoad> workspace_;  // all loads of one call, a cache
};

}  // namespace hydroflex::structure
