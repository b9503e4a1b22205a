/// @file
/// ∂χ/∂z on the calm free surface z = 0 of a local potential χ (odd in z: χ = 0 on z = 0, the local
/// problem of method.md §3.1), the kinematic source of the free-surface marcher: −χ(z = −ε)/ε + O(ε²)
/// from the representation formula of the body's boundary values (BoundaryProblem::potential_at).
///
/// The waterline junction of constant panels (docs/theory/rankine.md §5, "The waterline junction").
/// A constant panel whose top edge lies on z = 0 carries its centroid value χ_j up to the waterline,
/// and its odd image −χ_j above it: the discrete dipole layer jumps by 2χ_j across the waterline,
/// whereas the exact χ is continuous and zero there. A dipole layer with a jump along a line is a
/// line vortex of that strength (Hess & Smith 1967), so the representation formula gives ∂χ/∂z ≈
/// χ_j/(π d) at a distance d from the waterline — a spurious term whose integral over the free
/// surface grows like ln(1/d_min) as the first free-surface panel next to the hull thins, at a fixed
/// body (measured: docs/validation.md, "The waterline junction"). With
/// `waterline_ramp`, the dipole of each such panel (and of its images) is evaluated with the
/// strength rising linearly from zero at the waterline edge, χ_j t/t̄ (t the fraction of the way
/// from that edge to the opposite side, t̄ its area mean, so that the panel's mean strength and far
/// field are kept), integrated over strips parallel to the edge graded down to a quarter of the
/// field point's distance. The source part (∂χ/∂n) is unchanged: a jump of a source density gives
/// only a logarithmically singular ∂χ/∂z, whose integral converges.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

#include "hydroflex/rankine/boundary_problem.hpp"

namespace hydroflex::rankine {

class LocalVerticalDerivative {
 public:
  /// `local`: the local problem (odd z image); it must outlive this object. `points`: where ∂χ/∂z
  /// is wanted (on z = 0; their z is replaced by −vertical_step). `waterline_ramp`: the junction
  /// treatment above (constant body panels only; with a B-spline body it is ignored).
  LocalVerticalDerivative(const BoundaryProblem& local, const std::vector<Vec3>& points, double vertical_step,
                          bool waterline_ramp);

  /// ∂χ/∂z at the points for body potential and normal-derivative coefficients of `local`.
  [[nodiscard]] VectorX operator()(const VectorX& body_potential,
                                   const VectorX& body_normal_derivative) const;

  /// Body panels with an edge on the waterline whose dipole is ramped (0 without the ramp).
  [[nodiscard]] std::size_t num_waterline_panels() const { return num_waterline_panels_; }
  /// Total length of their waterline edges (stored body; images not counted), m.
  [[nodiscard]] double ramped_waterline_length() const { return ramped_waterline_length_; }

 private:
  const BoundaryProblem* local_;
  std::vector<Vec3> points_;  ///< at z = −vertical_step
  double vertical_step_;
  /// Change of χ at the points per body potential coefficient: ramped minus constant dipole.
  Eigen::SparseMatrix<double> ramp_correction_;
  std::size_t num_waterline_panels_ = 0;
  double ramped_waterline_length_ = 0.0;
};

}  // namespace hydroflex::rankine
