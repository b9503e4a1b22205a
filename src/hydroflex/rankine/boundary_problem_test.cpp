// Closed-body and local-problem checks of the assembled panel system (method.md §3.6):
// row sums of D on a closed sphere, the sphere's added mass ½ρV, the floating hemisphere's
// infinite-frequency heave added mass 0.5ρV (odd image = translating sphere) and surge (Hulme).
#include "hydroflex/rankine/boundary_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/rankine/rigid_modes.hpp"

namespace hydroflex::rankine {
namespace {

using core::kPi;

/// A_ij = ρ·copies·∬ N_j n_i dS through the problem's basis (coefficients of the body data from the
/// centroid values of n_j; force weights ∬ n_i B_c dS).
double added_mass(const BoundaryProblem& problem, RigidDof i, RigidDof j, double density) {
  const SurfaceBasis& basis = problem.body_basis();
  const VectorX nj = basis.coefficients_from_values(generalized_normal(problem.body(), j));
  const VectorX wi = basis.integration_weights(generalized_normal(problem.body(), i));
  return density * wi.dot(problem.solve(nj, VectorX()).body_potential) * problem.symmetry().body_copies();
}

/// The local (odd z image) problem of the quarter hemisphere with `basis`.
BoundaryProblem local_hemisphere_problem(int azimuth, int polar, Symmetry symmetry, BasisKind basis) {
  BoundaryProblemOptions options;
  options.basis = basis;
  options.body_grid =
      GridTopology{polar, azimuth / 4, GridEdge::open, GridEdge::open, GridEdge::plane_y, GridEdge::plane_x};
  return BoundaryProblem(
      hemisphere_panels(HemisphereMeshOptions{1.0, azimuth, polar, false, MeshPart::quarter}), {}, symmetry,
      options);
}

TEST(BoundaryProblem, RowSumsOfDipoleMatrixOnClosedSphereAreTwoPi) {
  HemisphereMeshOptions mesh{
      .radius = 1.0, .num_azimuth = 16, .num_polar = 6, .full_sphere = true, .part = MeshPart::full};
  const auto panels = hemisphere_panels(mesh);
  const auto m = assemble_influence_matrices(panels, Symmetry{});
  // Σ_j D_ij is the solid angle of the closed polyhedron seen from its own centroid: exactly 2π
  // for the exact integrals; the Gauss/monopole far field of distant panels adds O(1e-4) errors.
  for (Eigen::Index i = 0; i < m.dipole.rows(); ++i) {
    EXPECT_NEAR(m.dipole.row(i).sum(), 2.0 * kPi, 2e-3) << "row " << i;
  }
  const auto exact = assemble_influence_matrices(panels, Symmetry{}, PanelIntegralOptions{1e9, 1e9});
  for (Eigen::Index i = 0; i < exact.dipole.rows(); ++i) {
    EXPECT_NEAR(exact.dipole.row(i).sum(), 2.0 * kPi, 1e-10) << "row " << i;  // round-off only
  }
}

TEST(BoundaryProblem, QuarterSphereWithEvenImagesReproducesFullRowSums) {
  HemisphereMeshOptions mesh{
      .radius = 1.0, .num_azimuth = 16, .num_polar = 6, .full_sphere = true, .part = MeshPart::quarter};
  const auto panels = hemisphere_panels(mesh);
  const auto m = assemble_influence_matrices(panels, Symmetry{Parity::even, Parity::even, Parity::none},
                                             PanelIntegralOptions{1e9, 1e9});
  for (Eigen::Index i = 0; i < m.dipole.rows(); ++i) EXPECT_NEAR(m.dipole.row(i).sum(), 2.0 * kPi, 1e-10);
}

// Added mass of a sphere in unbounded fluid: ½ρV exactly. Constant panels converge as O(h²);
// the finest mesh here must be within 1 % and the observed order must be ≈ 2 (≥ 1.5).
TEST(BoundaryProblem, SphereSurgeAddedMassConvergesToHalfDisplacedMass) {
  const double density = 1025.0;
  const double exact = 0.5 * density * 4.0 / 3.0 * kPi;
  std::vector<double> errors;
  for (const int refinement : {1, 2, 4}) {
    HemisphereMeshOptions mesh{.radius = 1.0,
                               .num_azimuth = 16 * refinement,
                               .num_polar = 4 * refinement,
                               .full_sphere = true,
                               .part = MeshPart::quarter};
    BoundaryProblem problem(hemisphere_panels(mesh), {}, Symmetry{Parity::odd, Parity::even, Parity::none});
    errors.push_back(std::abs(added_mass(problem, RigidDof::surge, RigidDof::surge, density) / exact - 1.0));
  }
  EXPECT_LT(errors.back(), 0.01);
  const double order = std::log2(errors[1] / errors[2]);
  EXPECT_GT(order, 1.5) << "errors " << errors[0] << " " << errors[1] << " " << errors[2];
  RecordProperty("observed_order", std::to_string(order));
  std::printf("sphere A11 relative errors %.3e %.3e %.3e, observed order %.2f\n", errors[0], errors[1],
              errors[2], order);
}

// Local problem (φ = 0 on z = 0 by the odd z image) of the floating hemisphere in heave: the
// image body is the whole sphere translating vertically, so a0_33 = ½ρ(4/3πa³)/2 = 0.5ρV_hemi.
TEST(BoundaryProblem, HemisphereLocalHeaveAddedMassIsHalfDisplacedMass) {
  const double density = 1025.0;
  const double volume = 2.0 / 3.0 * kPi;
  std::vector<double> errors;
  for (const int refinement : {1, 2, 4}) {
    HemisphereMeshOptions mesh{.radius = 1.0,
                               .num_azimuth = 16 * refinement,
                               .num_polar = 4 * refinement,
                               .full_sphere = false,
                               .part = MeshPart::quarter};
    BoundaryProblem problem(hemisphere_panels(mesh), {}, Symmetry{Parity::even, Parity::even, Parity::odd});
    errors.push_back(std::abs(
        added_mass(problem, RigidDof::heave, RigidDof::heave, density) / (0.5 * density * volume) - 1.0));
  }
  EXPECT_LT(errors.back(), 0.01);  // same discretisation as the sphere test above
  const double order = std::log2(errors[1] / errors[2]);
  EXPECT_GT(order, 1.5);
  std::printf("hemisphere a0_33 relative errors %.3e %.3e %.3e, observed order %.2f\n", errors[0], errors[1],
              errors[2], order);
}

// The same with the bi-quadratic B-spline basis: measured relative errors 4.54e-2, 1.16e-2, 2.78e-3
// (16 × 4, 32 × 8, 64 × 16 quarter-grid panels), order 2.06 — as constant panels: the flat-panel
// geometry (O(h²) faceting of the sphere) dominates, not the basis. Bounds: < 0.5 % on the fine
// mesh, order > 1.8. Surge a0_11 on 64 × 16: 0.27385 (constant panels 0.27507; Hulme 0.2732).
TEST(BoundaryProblem, HemisphereLocalHeaveAddedMassConvergesWithBSplines) {
  const double density = 1025.0;
  const double volume = 2.0 / 3.0 * kPi;
  std::vector<double> errors;
  for (const int refinement : {1, 2, 4}) {
    const auto problem =
        local_hemisphere_problem(16 * refinement, 4 * refinement,
                                 Symmetry{Parity::even, Parity::even, Parity::odd}, BasisKind::bspline);
    errors.push_back(std::abs(
        added_mass(problem, RigidDof::heave, RigidDof::heave, density) / (0.5 * density * volume) - 1.0));
  }
  const double order = std::log2(errors[1] / errors[2]);
  std::printf("hemisphere a0_33 with B-splines: relative errors %.3e %.3e %.3e, observed order %.2f\n",
              errors[0], errors[1], errors[2], order);
  EXPECT_LT(errors.back(), 0.005);
  EXPECT_GT(order, 1.8);
  // Surge with B-splines on 64 × 16: Hulme μ11(∞) = 0.2732, 2 % as for constant panels.
  const auto surge =
      local_hemisphere_problem(64, 16, Symmetry{Parity::odd, Parity::even, Parity::odd}, BasisKind::bspline);
  const double mu = added_mass(surge, RigidDof::surge, RigidDof::surge, density) / (density * volume);
  std::printf("hemisphere a0_11/(rho V) with B-splines = %.5f (Hulme 0.2732)\n", mu);
  EXPECT_NEAR(mu, 0.2732, 0.02 * 0.2732);
}

// Surge: no closed form; Hulme (1982) lists μ11(∞) = 0.2732 and WAMIT gives 0.2742 (references.md
// §2.2). The waterline singularity of the odd image slows convergence, so 2 % on the fine mesh.
TEST(BoundaryProblem, HemisphereLocalSurgeAddedMassMatchesHulmeInfiniteFrequency) {
  const double density = 1025.0;
  const double volume = 2.0 / 3.0 * kPi;
  HemisphereMeshOptions mesh{
      .radius = 1.0, .num_azimuth = 64, .num_polar = 16, .full_sphere = false, .part = MeshPart::quarter};
  BoundaryProblem problem(hemisphere_panels(mesh), {}, Symmetry{Parity::odd, Parity::even, Parity::odd});
  const double mu = added_mass(problem, RigidDof::surge, RigidDof::surge, density) / (density * volume);
  std::printf("hemisphere a0_11/(rho V) = %.5f (Hulme 0.2732)\n", mu);
  EXPECT_NEAR(mu, 0.2732, 0.02 * 0.2732);
}

TEST(BoundaryProblem, SymmetricAndFullMeshesGiveTheSameAddedMass) {
  const double density = 1000.0;
  HemisphereMeshOptions full{
      .radius = 1.0, .num_azimuth = 16, .num_polar = 4, .full_sphere = false, .part = MeshPart::full};
  HemisphereMeshOptions quarter = full;
  quarter.part = MeshPart::quarter;
  BoundaryProblem pf(hemisphere_panels(full), {}, Symmetry{Parity::none, Parity::none, Parity::odd});
  BoundaryProblem pq(hemisphere_panels(quarter), {}, Symmetry{Parity::even, Parity::even, Parity::odd});
  const double af = added_mass(pf, RigidDof::heave, RigidDof::heave, density);
  const double aq = added_mass(pq, RigidDof::heave, RigidDof::heave, density);
  EXPECT_NEAR(af / aq, 1.0, 1e-10);  // identical discrete problems: round-off only
}

// Recomputing the body rows of the free-surface dipole block by blocks (store_free_surface_dipole =
// false, the low-memory path) must give the same Dirichlet-to-Neumann matrix, adjoint weights and
// solves as holding it: the same integrals summed in the same order, so to round-off (1e-12).
TEST(BoundaryProblem, RecomputedFreeSurfaceDipoleBlockMatchesTheStoredOne) {
  const auto body = hemisphere_panels(HemisphereMeshOptions{1.0, 16, 4, false, MeshPart::quarter});
  const auto fs = polar_free_surface_panels(PolarFreeSurfaceOptions{1.0, 4.0, 16, 0.5, MeshPart::quarter});
  BoundaryProblemOptions options;
  options.body_normal_data = false;
  options.basis = BasisKind::bspline;
  options.body_grid =
      GridTopology{4, 4, GridEdge::open, GridEdge::open, GridEdge::plane_y, GridEdge::plane_x};
  options.free_surface_grid = GridTopology{static_cast<int>(fs.size()) / 4,
                                           4,
                                           GridEdge::open,
                                           GridEdge::open,
                                           GridEdge::plane_y,
                                           GridEdge::plane_x};
  options.dirichlet_to_neumann_block = 7;  // several blocks, the last one partial
  const Symmetry symmetry{Parity::even, Parity::even, Parity::none};
  const BoundaryProblem stored(body, fs, symmetry, options);
  options.store_free_surface_dipole = false;
  const BoundaryProblem recomputed(body, fs, symmetry, options);
  const MatrixX a = stored.dirichlet_to_neumann_matrix();
  const MatrixX b = recomputed.dirichlet_to_neumann_matrix();
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12 * a.cwiseAbs().maxCoeff());
  const VectorX w = VectorX::LinSpaced(stored.num_body(), 0.5, 1.5);
  const VectorX ua = stored.adjoint_body_functional(w);
  const VectorX ub = recomputed.adjoint_body_functional(w);
  EXPECT_LT((ua - ub).cwiseAbs().maxCoeff(), 1e-12 * ua.cwiseAbs().maxCoeff());
  const VectorX psi = VectorX::LinSpaced(stored.num_free_surface(), -1.0, 1.0);
  const auto sa = stored.solve(VectorX(), psi);
  const auto sb = recomputed.solve(VectorX(), psi);
  EXPECT_LT((sa.body_potential - sb.body_potential).cwiseAbs().maxCoeff(),
            1e-12 * sa.body_potential.cwiseAbs().maxCoeff());
}

TEST(BodyPanels, CrossingTheFreeSurfaceAndInvertedNormalsAreRejectedWithClearMessages) {
  HemisphereMeshOptions mesh{
      .radius = 1.0, .num_azimuth = 16, .num_polar = 4, .full_sphere = false, .part = MeshPart::quarter};
  auto panels = hemisphere_panels(mesh);
  EXPECT_NO_THROW(validate_body_panels(panels, 4.0));
  // Volume of the polyhedral hemisphere: below the exact 2π/3 (inscribed), within 10 %.
  EXPECT_NEAR(submerged_volume(panels, 4.0) / (2.0 / 3.0 * kPi), 1.0, 0.1);
  auto lifted = panels;
  for (auto& p : lifted) {
    for (auto& v : p.vertices) v.z() += 0.05;
    p.centroid.z() += 0.05;
  }
  try {
    validate_body_panels(lifted, 4.0);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("crosses the free surface"), std::string::npos) << e.what();
  }
  auto inverted = panels;
  for (auto& p : inverted) {
    std::vector<Vec3> reversed;
    for (int k = p.num_vertices - 1; k >= 0; --k) reversed.push_back(p.vertices[static_cast<std::size_t>(k)]);
    p = Panel::from_vertices(reversed);
  }
  try {
    validate_body_panels(inverted, 4.0);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inverted normals"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydroflex::rankine
