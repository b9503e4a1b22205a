// Validation of the time-domain radiation solver on the floating hemisphere with the default
// (built-in) settings: heave against Hulme (1982), surge against the partial Hulme table and WAMIT,
// A∞ against the exact local-problem value (references.md §2.1–2.2, method.md §3.6).
// Labels: validation, rankine (about 15 s in Release on 2 cores; it is the default run itself).
#include "hydroflex/rankine/radiation_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/number_table.hpp"
#include "hydroflex/core/shared_data_skip.hpp"
#include "hydroflex/rankine/hemisphere_mesh.hpp"
#include "hydroflex/rankine/hemisphere_radiation.hpp"

namespace hydroflex::rankine {
namespace {

using core::kGravity;
using core::kPi;

/// Rows of a reference table (core/number_table.hpp: '#' comments, header, empty cells NaN).
std::vector<std::vector<double>> read_csv(const std::string& path) {
  return core::read_number_table(path).rows;
}

constexpr double kDensity = 1025.0;
const double kVolume = 2.0 / 3.0 * kPi;  // a = 1 m

class HemisphereRadiation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto setup = hemisphere_radiation_setup(HemisphereRadiationSettings{});
    setup.options.density = kDensity;
    setup.options.dofs = {RigidDof::surge, RigidDof::heave};
    // Frequencies at ka = 0.05 … 4 in steps of 0.05: every tabulated ka ≤ 3 is one of them.
    setup.options.frequencies = default_hemisphere_frequencies(1.0);
    result_ = new RadiationResult(compute_radiation(setup.body, setup.free_surface, setup.options));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  /// Index of the computed frequency at ka (exact grid point).
  static Eigen::Index at_ka(double ka) {
    const auto i = static_cast<Eigen::Index>(std::lround(ka / 0.05)) - 1;
    EXPECT_NEAR(result_->frequencies[i] * result_->frequencies[i] / kGravity, ka, 1e-9);
    return i;
  }
  static double mu(Eigen::Index w, int dof) {
    return result_->added_mass[static_cast<std::size_t>(w)](dof, dof) / (kDensity * kVolume);
  }
  static double lambda(Eigen::Index w, int dof) {
    return result_->damping[static_cast<std::size_t>(w)](dof, dof) /
           (kDensity * kVolume * result_->frequencies[w]);
  }
  static RadiationResult* result_;
};
RadiationResult* HemisphereRadiation::result_ = nullptr;

TEST_F(HemisphereRadiation, InfiniteFrequencyAddedMassMatchesLocalProblemValues) {
  // Heave: exactly 0.5ρV (odd image = translating sphere); constant panels, 16 polar rows: the
  // sphere refinement study (boundary_problem_test) gives 0.25 % at this size, so 0.5 %.
  EXPECT_NEAR(result_->added_mass_infinite(1, 1) / (kDensity * kVolume), 0.5, 0.005 * 0.5);
  // Surge: Hulme μ11(∞) = 0.2732 (WAMIT 0.2742); 1 % (the two references differ by 0.4 %).
  EXPECT_NEAR(result_->added_mass_infinite(0, 0) / (kDensity * kVolume), 0.2732, 0.01 * 0.2732);
  // Surge and heave do not couple (different parity about x = 0).
  EXPECT_EQ(result_->added_mass_infinite(0, 1), 0.0);
}

TEST_F(HemisphereRadiation, HeaveMatchesHulme1982) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("validation/hulme1982_hemisphere_heave.csv");
  const auto rows =
      read_csv(std::string(HYDROFLEX_SHARED_DIR) + "/validation/hulme1982_hemisphere_heave.csv");
  double worst_mu = 0.0, worst_lambda = 0.0;
  int compared = 0;
  for (const auto& row : rows) {
    const double ka = row[0];
    if (ka < 0.1 - 1e-9 || ka > 3.0 + 1e-9) continue;
    const auto w = at_ka(ka);
    const double dmu = mu(w, 1) / row[1] - 1.0;
    std::printf("heave ka=%.2f mu33 %.4f (Hulme %.4f, %+.2f %%) lambda33 %.4f (Hulme %.4f, %+.2f %%)\n", ka,
                mu(w, 1), row[1], 100 * dmu, lambda(w, 1), row[2], 100 * (lambda(w, 1) / row[2] - 1.0));
    // The 2 % on μ33 over ka = 0.1–3 (measured max 0.18 %).
    EXPECT_LT(std::abs(dmu), 0.02) << "ka = " << ka << ": mu33 " << mu(w, 1) << " vs " << row[1];
    // λ33: the 2 % of the value (measured max 1.11 %, at ka = 3).
    const double dl = lambda(w, 1) - row[2];
    EXPECT_LT(std::abs(dl), 0.02 * row[2])
        << "ka = " << ka << ": lambda33 " << lambda(w, 1) << " vs " << row[2];
    worst_mu = std::max(worst_mu, std::abs(dmu));
    worst_lambda = std::max(worst_lambda, std::abs(dl / row[2]));
    ++compared;
  }
  EXPECT_EQ(compared, 17);  // ka = 0.1 … 1.0, 1.2 … 2.0, 2.5, 3.0
  std::printf("heave vs Hulme: max |d mu33| = %.2f %%, max |d lambda33|/lambda33 = %.2f %%\n", 100 * worst_mu,
              100 * worst_lambda);
}

TEST_F(HemisphereRadiation, SurgeMatchesHulmeTableWithin3Percent) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("validation/hulme1982_hemisphere_surge_partial.csv");
  const auto rows =
      read_csv(std::string(HYDROFLEX_SHARED_DIR) + "/validation/hulme1982_hemisphere_surge_partial.csv");
  double worst_mu = 0.0;
  int compared = 0;
  for (const auto& row : rows) {
    const double ka = row[0];
    if (!std::isfinite(ka) || ka < 0.1 - 1e-9 || ka > 3.0 + 1e-9) continue;
    const auto w = at_ka(ka);
    const double dmu = mu(w, 0) / row[1] - 1.0;
    std::printf("surge ka=%.2f mu11 %.4f (Hulme %.4f, %+.2f %%) lambda11 %.4f (Hulme %.4f)\n", ka, mu(w, 0),
                row[1], 100 * dmu, lambda(w, 0), row.size() > 2 ? row[2] : std::nan(""));
    // The 3 % (measured max 2.09 % at ka = 0.7, where this partial table's value is 1.2 %
    // above WAMIT's at the same kR and breaks the smooth trend of its neighbours; ≤ 0.7 % elsewhere).
    EXPECT_LT(std::abs(dmu), 0.03) << "ka = " << ka << ": mu11 " << mu(w, 0) << " vs " << row[1];
    worst_mu = std::max(worst_mu, std::abs(dmu));
    if (row.size() > 2 && std::isfinite(row[2])) {
      // The 3 % of max(λ11, 0.05) (measured ≤ 1.3 % for ka = 0.4–1.4 with the default
      // mesh). Below ka 0.4, λ11 ≤ 0.026 is two orders under its peak, at the noise level of the
      // truncated record: 3 % of 0.05 absolute there.
      const double dl = lambda(w, 0) - row[2];
      EXPECT_LT(std::abs(dl), 0.03 * std::max(row[2], 0.05))
          << "ka = " << ka << ": lambda11 " << lambda(w, 0) << " vs " << row[2];
    }
    ++compared;
  }
  EXPECT_EQ(compared, 17);
  std::printf("surge vs Hulme: max |d mu11| = %.2f %%\n", 100 * worst_mu);
}

TEST_F(HemisphereRadiation, SurgeMatchesWamitWithin3Percent) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("validation/wamit_hemisphere_R5_depth50.csv");
  // WAMIT R = 5 m in h/R = 10: compared at the same kR (deep enough for kR ≥ 0.3: tanh(kh) > 0.995).
  const auto rows =
      read_csv(std::string(HYDROFLEX_SHARED_DIR) + "/validation/wamit_hemisphere_R5_depth50.csv");
  int compared = 0;
  for (const auto& row : rows) {
    const double kr = row[2];
    if (kr < 0.3 || kr > 3.0) continue;
    // Linear interpolation of our ka grid (step 0.05; curvature error < 0.3 %).
    const double position = kr / 0.05 - 1.0;
    const auto i = static_cast<Eigen::Index>(std::floor(position));
    const double f = position - static_cast<double>(i);
    const double mu11 = (1 - f) * mu(i, 0) + f * mu(i + 1, 0);
    const double allowed = 0.03;  // the criterion (measured max 0.7 %)
    std::printf("surge kR=%.4f mu11 %.4f (WAMIT %.4f, %+.2f %%)\n", kr, mu11, row[3],
                100 * (mu11 / row[3] - 1.0));
    EXPECT_NEAR(mu11 / row[3], 1.0, allowed) << "kR = " << kr;
    // Damping: same bound as against Hulme's table (3 % of max(λ11, 0.05), see above).
    const double lambda11 = (1 - f) * lambda(i, 0) + f * lambda(i + 1, 0);
    std::printf("surge kR=%.4f lambda11 %.4f (WAMIT %.4f)\n", kr, lambda11, row[4]);
    EXPECT_LT(std::abs(lambda11 - row[4]), 0.03 * std::max(row[4], 0.05)) << "kR = " << kr;
    ++compared;
  }
  EXPECT_GT(compared, 5);
}

// Free heave decay from the time-domain impulse response (Cummins equation with a0, K(t) and the
// hydrostatic stiffness ρgπa², mass ρV) against the frequency-domain A(ω), B(ω) of the same run:
// the decay's damped frequency and logarithmic decrement must follow from the root of
// −ω²(m + A(ω)) + iωB(ω) + C = 0 (light damping, ζ ≈ 0.09). The frequency dependence of A and B
// makes the real-ω light-damping estimate ζ = B/(2(m + A)ω) approximate: it ignores dB/dω, which
// is steep at the natural frequency (λ33 falls 15 % between ka = 0.9 and 1.1). Measured: period
// 0.8 % short, decrement 12.4 % larger (the same 0.590–0.602 over 5 cycles, i.e. a clean pole).
// Bounds: 2 % on the period, 15 % on the decrement.
TEST_F(HemisphereRadiation, FreeHeaveDecayIsConsistentWithAddedMassAndDamping) {
  const double rho_v = kDensity * kVolume;
  const double mass = rho_v, stiffness = kDensity * kGravity * kPi;
  const double dt = result_->times[1] - result_->times[0];
  const Eigen::Index n = result_->times.size();
  VectorX kernel(n);
  for (Eigen::Index i = 0; i < n; ++i)
    kernel[i] = result_->impulse_response[static_cast<std::size_t>(i)](1, 1);
  // Cummins: (m + a0) ẍ = −C x − ∫K(t−τ) ẋ(τ) dτ; velocity Verlet with the convolution by the
  // trapezoidal rule on the stored velocities (explicit part) — second order.
  const double a0 = result_->added_mass_infinite(1, 1);
  std::vector<double> x(static_cast<std::size_t>(n), 0.0), v(static_cast<std::size_t>(n), 0.0);
  x[0] = 0.01;
  auto memory = [&](Eigen::Index step, double v_now) {
    double sum = 0.5 * kernel[0] * v_now + 0.5 * kernel[step] * v[0];
    for (Eigen::Index j = 1; j < step; ++j) sum += kernel[step - j] * v[static_cast<std::size_t>(j)];
    return step == 0 ? 0.0 : sum * dt;
  };
  double acc = -stiffness * x[0] / (mass + a0);
  for (Eigen::Index i = 1; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    x[ui] = x[ui - 1] + dt * v[ui - 1] + 0.5 * dt * dt * acc;
    // Implicit in v through the K(0) term: solve the scalar linear equation.
    const double predicted_v = v[ui - 1] + 0.5 * dt * acc;
    const double rest = memory(i, 0.0);
    const double k0 = 0.5 * kernel[0] * dt;
    const double v_new = (predicted_v + 0.5 * dt * (-stiffness * x[ui] - rest) / (mass + a0)) /
                         (1.0 + 0.5 * dt * k0 / (mass + a0));
    v[ui] = v_new;
    acc = (-stiffness * x[ui] - rest - k0 * v_new) / (mass + a0);
  }
  // Upward zero crossings → damped period; successive maxima → logarithmic decrement.
  std::vector<double> crossings, peaks;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < 0.0 && x[i] >= 0.0)
      crossings.push_back(dt * (static_cast<double>(i) - x[i] / (x[i] - x[i - 1])));
    if (i + 1 < x.size() && x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0.0) peaks.push_back(x[i]);
  }
  ASSERT_GE(crossings.size(), 3U);
  ASSERT_GE(peaks.size(), 3U);
  const double period = crossings[2] - crossings[1];
  const double decrement = std::log(peaks[1] / peaks[2]);
  // Frequency-domain prediction: iterate ω on −ω²(m + A(ω)) + C = 0 with A interpolated on the ka grid.
  auto interpolate = [&](const std::vector<core::MatrixX>& table, double omega) {
    const double position = omega * omega / kGravity / 0.05 - 1.0;
    const auto i = static_cast<std::size_t>(std::floor(position));
    const double f = position - static_cast<double>(i);
    return (1 - f) * table[i](1, 1) + f * table[i + 1](1, 1);
  };
  double omega = std::sqrt(stiffness / (mass + a0));
  for (int it = 0; it < 50; ++it)
    omega = std::sqrt(stiffness / (mass + interpolate(result_->added_mass, omega)));
  const double zeta =
      interpolate(result_->damping, omega) / (2.0 * (mass + interpolate(result_->added_mass, omega)) * omega);
  const double predicted_period = 2.0 * kPi / (omega * std::sqrt(1.0 - zeta * zeta));
  const double predicted_decrement = 2.0 * kPi * zeta / std::sqrt(1.0 - zeta * zeta);
  std::printf(
      "free heave decay: period %.4f s (frequency domain %.4f), log decrement %.4f (%.4f), zeta %.4f\n",
      period, predicted_period, decrement, predicted_decrement, zeta);
  EXPECT_NEAR(period / predicted_period, 1.0, 0.02);
  EXPECT_NEAR(decrement / predicted_decrement, 1.0, 0.15);
}

TEST(RadiationSolver, RejectsBodyOutsideTheQuarterAndBadOptions) {
  HemisphereRadiationSettings settings;
  settings.num_azimuth = 16;
  settings.num_polar = 4;
  settings.free_surface_radius = 5.0;
  auto setup = hemisphere_radiation_setup(settings);
  auto body = setup.body;
  for (auto& p : body) p.centroid.x() -= 10.0, p.vertices[0].x() -= 10.0;
  EXPECT_THROW((void)compute_radiation(body, setup.free_surface, setup.options), core::InputError);
  setup.options.frequencies = {-1.0};
  try {
    (void)compute_radiation(setup.body, setup.free_surface, setup.options);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frequencies"), std::string::npos) << e.what();
  }
}

// The half-body path (images about y = 0 only, as for ships) must reproduce the quarter path
// (images about x = 0 and y = 0) on the same, mirror-symmetric hemisphere: the two systems differ
// only by the order of summation of the same panel integrals, so the impulse responses agree to
// round-off (1e-9 of their peak). Filter and the default B-spline basis included (both ends of the
// half grids are mirrored about y = 0; the quarter's x = 0 end becomes interior).
TEST(RadiationSolver, HalfBodyPathReproducesQuarterPath) {
  HemisphereRadiationSettings settings;
  settings.num_azimuth = 16;
  settings.num_polar = 4;
  settings.free_surface_radius = 6.0;
  settings.duration = 6.0;
  auto quarter = hemisphere_radiation_setup(settings);
  quarter.options.dofs = {RigidDof::surge, RigidDof::heave, RigidDof::pitch};
  quarter.options.frequencies = {1.0, 3.0};
  quarter.options.echo_time_constant = 0.0;
  auto half_options = quarter.options;
  half_options.fore_aft_symmetric = false;
  // Half grids: both azimuthal ends lie on the plane y = 0 (B-spline mirror ghosts there).
  const int half_sectors = num_sectors(settings.num_azimuth, MeshPart::half);
  half_options.boundary.body_grid = GridTopology{settings.num_polar, half_sectors,      GridEdge::open,
                                                 GridEdge::open,     GridEdge::plane_y, GridEdge::plane_y};
  half_options.boundary.free_surface_grid = GridTopology{quarter.options.boundary.free_surface_grid->rows,
                                                         half_sectors,
                                                         GridEdge::open,
                                                         GridEdge::open,
                                                         GridEdge::plane_y,
                                                         GridEdge::plane_y};
  half_options.filter_sectors = num_sectors(settings.num_azimuth, MeshPart::half);
  half_options.filter_rings = quarter.options.filter_rings;
  const auto half_body = hemisphere_panels(HemisphereMeshOptions{1.0, 16, 4, false, MeshPart::half});
  const auto fs_radii = PolarFreeSurfaceOptions{1.0, 6.0, 16, settings.radial_size_ratio, MeshPart::half};
  const auto half_fs = polar_free_surface_panels(fs_radii);
  ASSERT_EQ(half_fs.size(), 2 * quarter.free_surface.size());
  const auto a = compute_radiation(quarter.body, quarter.free_surface, quarter.options);
  const auto b = compute_radiation(half_body, half_fs, half_options);
  const double scale = a.added_mass_infinite.cwiseAbs().maxCoeff();
  EXPECT_LT((a.added_mass_infinite - b.added_mass_infinite).cwiseAbs().maxCoeff(), 1e-9 * scale);
  double peak = 0.0, difference = 0.0;
  for (std::size_t n = 0; n < a.impulse_response.size(); ++n) {
    peak = std::max(peak, a.impulse_response[n].cwiseAbs().maxCoeff());
    difference = std::max(difference, (a.impulse_response[n] - b.impulse_response[n]).cwiseAbs().maxCoeff());
  }
  std::printf("half vs quarter: A_inf %.2e, K %.2e of the peak\n",
              (a.added_mass_infinite - b.added_mass_infinite).cwiseAbs().maxCoeff() / scale,
              difference / peak);
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(difference, 1e-9 * peak);
  // Surge–pitch coupling exists (same parity); surge–heave vanishes: exactly on the quarter path
  // (different x parity, not computed), to round-off on the half path (same group there).
  EXPECT_GT(std::abs(a.added_mass_infinite(0, 2)), 1e-3 * scale);
  EXPECT_EQ(a.added_mass_infinite(0, 1), 0.0);
  EXPECT_LT(std::abs(b.added_mass_infinite(0, 1)), 1e-9 * scale);
}

TEST(RadiationSolver, TransformOfAnalyticImpulseResponse) {
  // K(t) = e^{−αt}: B(ω) = α/(α² + ω²), ∫K sin ωt = ω/(α² + ω²). Δt = 1e-3, T = 30/α: trapezoid
  // error O(Δt²) ≈ 1e-7 relative and truncation e^{−30}: 1e-6 is a safe bound.
  const double alpha = 2.0, dt = 1e-3;
  VectorX k(15001);
  for (Eigen::Index i = 0; i < k.size(); ++i) k[i] = std::exp(-alpha * static_cast<double>(i) * dt);
  for (const double omega : {0.5, 2.0, 7.0}) {
    const auto c = impulse_response_transform(k, dt, 3.0, omega, 0.0);
    EXPECT_NEAR(c.damping, alpha / (alpha * alpha + omega * omega), 1e-6);
    EXPECT_NEAR(c.added_mass, 3.0 - 1.0 / (alpha * alpha + omega * omega), 1e-6);
  }
}

}  // namespace
}  // namespace hydroflex::rankine
