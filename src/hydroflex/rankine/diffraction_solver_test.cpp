// Validation of the time-domain diffraction solver on the floating hemisphere (deep water):
// exciting forces against the Haskind relation with the radiation damping of Hulme (1982) and of
// our own compute_radiation on the same mesh, the Froude–Krylov part against its exact integral,
// the low-frequency limit X3 → ρgπa², and a mesh refinement of the heave force.
// Labels: validation, rankine (about 30 s of CPU in RelWithDebInfo; the default mesh is needed for
// the 3 % comparison with Hulme).
#include "hydroflex/rankine/diffraction_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/number_table.hpp"
#include "hydroflex/core/shared_data_skip.hpp"
#include "hydroflex/rankine/hemisphere_radiation.hpp"

namespace hydroflex::rankine {
namespace {

using core::kGravity;
using core::kPi;

constexpr double kDensity = 1025.0;
const double kVolume = 2.0 / 3.0 * kPi;                 // a = 1 m
const double kHeaveStatic = kDensity * kGravity * kPi;  // ρgπa²

/// ka → {μ, λ} of a Hulme table (core::read_number_table; rows without λ and the ka = inf row skipped).
std::map<double, std::pair<double, double>> read_hulme(const std::string& name) {
  const auto table = core::read_number_table(std::string(HYDROFLEX_SHARED_DIR) + "/validation/" + name);
  std::map<double, std::pair<double, double>> rows;
  for (const auto& row : table.rows) {
    if (row.size() < 3 || !std::isfinite(row[0]) || !std::isfinite(row[2])) continue;
    rows[row[0]] = {row[1], row[2]};
  }
  return rows;
}

// ka = 0.2 and below: DiffractionSolver.LowFrequencyHeaveForceTendsToHydrostaticValue (coarse mesh).
const std::vector<double> kKa{0.5, 0.8, 1.2, 2.0, 3.0};

DiffractionOptions options_for(const HemisphereRadiationSetup& setup, const std::vector<double>& ka) {
  DiffractionOptions o;
  static_cast<WaveRunOptions&>(o) = wave_run_options_from(setup.options);
  o.density = kDensity;
  o.dofs = {RigidDof::surge, RigidDof::heave};
  for (const double k : ka) o.frequencies.push_back(std::sqrt(k * kGravity));
  return o;
}

class HemisphereDiffraction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto setup = hemisphere_radiation_setup(HemisphereRadiationSettings{});
    const auto o = options_for(setup, kKa);
    setup.options.density = kDensity;
    setup.options.dofs = o.dofs;
    setup.options.frequencies = o.frequencies;
    radiation_ = new RadiationResult(compute_radiation(setup.body, setup.free_surface, setup.options));
    diffraction_ = new DiffractionResult(compute_diffraction(setup.body, setup.free_surface, o));
    std::printf("diffraction: %lld steps, setup %.1f s, marching %.1f s\n", diffraction_->steps,
                diffraction_->setup_seconds, diffraction_->marching_seconds);
  }
  static void TearDownTestSuite() {
    delete radiation_;
    delete diffraction_;
  }
  static std::complex<double> force(std::size_t w, int dof) {
    return diffraction_->exciting_force[w][static_cast<std::size_t>(dof)];
  }
  static RadiationResult* radiation_;
  static DiffractionResult* diffraction_;
};
RadiationResult* HemisphereDiffraction::radiation_ = nullptr;
DiffractionResult* HemisphereDiffraction::diffraction_ = nullptr;

TEST_F(HemisphereDiffraction, HaskindRelationWithOwnRadiationDamping) {
  // Same mesh, two independent computations (impulse-response damping vs exciting force in a
  // regular wave): measured heave within 0.3 %, surge within 0.5 % (ka 0.5–3). Bounds 1.5 % and
  // 2 %: the damping's own record-length error (≈ 1 %, radiation_solver_test) enters as half.
  // (Below ka ≈ 0.3 the surge damping, two orders below its peak, is at the noise level of the
  // impulse response: 10 % would be allowed there.)
  for (std::size_t w = 0; w < kKa.size(); ++w) {
    const double omega = diffraction_->frequencies[static_cast<Eigen::Index>(w)];
    for (int j = 0; j < 2; ++j) {
      const auto dof = diffraction_->dofs[static_cast<std::size_t>(j)];
      const double b = radiation_->damping[w](j, j);
      const double haskind = haskind_exciting_force(dof, b, omega, kDensity, kGravity);
      const double error = std::abs(force(w, j)) / haskind - 1.0;
      std::printf("ka %.2f %-5s |X| %9.1f N/m  Haskind(own B) %9.1f  %+.2f %%  phase %+.3f rad\n", kKa[w],
                  std::string(dof_name(dof)).c_str(), std::abs(force(w, j)), haskind, 100 * error,
                  std::arg(force(w, j)));
      const double bound = dof == RigidDof::heave ? 0.015 : (kKa[w] < 0.3 ? 0.10 : 0.02);
      EXPECT_LT(std::abs(error), bound) << dof_name(dof) << " ka " << kKa[w];
    }
  }
}

TEST_F(HemisphereDiffraction, ExcitingForceMatchesHaskindFromHulme) {
  HYDROFLEX_SKIP_WITHOUT_SHARED_FILE("validation/hulme1982_hemisphere_heave.csv");
  // |X| = √(2ρg²B33/(ωk)) (heave), √(4ρg²B11/(ωk)) (surge) with Hulme's λ = B/(ρVω). The issue's
  // 3 % (|X| ∝ √B, so this is 6 % on B — the radiation test holds B to 2 %, here it is the
  // independent diffraction solve that is checked). Measured: heave max 0.6 %, surge max 0.2 %.
  const auto heave = read_hulme("hulme1982_hemisphere_heave.csv");
  const auto surge = read_hulme("hulme1982_hemisphere_surge_partial.csv");
  int compared = 0;
  for (std::size_t w = 0; w < kKa.size(); ++w) {
    const double omega = diffraction_->frequencies[static_cast<Eigen::Index>(w)];
    for (int j = 0; j < 2; ++j) {
      const auto dof = diffraction_->dofs[static_cast<std::size_t>(j)];
      const auto& table = dof == RigidDof::heave ? heave : surge;
      const auto row = table.find(kKa[w]);
      if (row == table.end()) continue;
      // Surge below ka 0.4: λ11 ≤ 0.026 is given with 2–3 digits only.
      if (dof == RigidDof::surge && kKa[w] < 0.4) continue;
      const double b = row->second.second * kDensity * kVolume * omega;
      const double haskind = haskind_exciting_force(dof, b, omega, kDensity, kGravity);
      const double error = std::abs(force(w, j)) / haskind - 1.0;
      std::printf("ka %.2f %-5s |X|/(rho g pi a2) %.4f  Haskind(Hulme) %.4f  %+.2f %%\n", kKa[w],
                  std::string(dof_name(dof)).c_str(), std::abs(force(w, j)) / kHeaveStatic,
                  haskind / kHeaveStatic, 100 * error);
      EXPECT_LT(std::abs(error), 0.03) << dof_name(dof) << " ka " << kKa[w];
      ++compared;
    }
  }
  EXPECT_EQ(compared, 8);  // heave at every ka, surge at 0.5, 0.8, 1.2
}

TEST_F(HemisphereDiffraction, FroudeKrylovHeaveForceMatchesItsExactIntegral) {
  // F_FK,3 = 2πρg ∫₀^a e^{−k√(a²−r²)} J0(kr) r dr for a hemisphere (the azimuthal average of
  // cos(kx) is J0(kr); n3 dS projects onto the waterplane disc). Midpoint rule with 4000 points
  // (error < 1e-6). Panel quadrature of the constant-panel mesh (centroid values): 0.5 %.
  for (std::size_t w = 0; w < kKa.size(); ++w) {
    const double k = kKa[w];
    if (k > 2.5) continue;  // F_FK,3 passes through zero near ka = 3 (relative error meaningless)
    double integral = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const double r = (i + 0.5) / n;
      integral += std::exp(-k * std::sqrt(1.0 - r * r)) * std::cyl_bessel_j(0.0, k * r) * r / n;
    }
    const double exact = 2.0 * kPi * kDensity * kGravity * integral;
    const auto fk = diffraction_->froude_krylov_force[w][1];
    std::printf("ka %.2f FK heave %.1f exact %.1f (%+.3f %%), phase %.2e\n", k, std::abs(fk), exact,
                100 * (std::abs(fk) / exact - 1), std::arg(fk));
    EXPECT_NEAR(std::abs(fk) / exact, 1.0, 0.005) << "ka " << k;
    EXPECT_NEAR(std::arg(fk), 0.0, 1e-3);  // the pressure is in phase with the crest at the origin
  }
}

TEST(DiffractionSolver, LowFrequencyHeaveForceTendsToHydrostaticValue) {
  // ka → 0: X3 → ρgπa² (the wave is a slow change of the water level; Newman 1977 §6.20), with a
  // deficit O(ka). Coarse mesh (the limit, not the mesh, is checked): at ka = 0.01 the deficit of
  // the exact Froude–Krylov integral is 0.6 %; bound |X3|/(ρgπa²) ∈ [0.97, 1.005], phase < 0.02 rad.
  HemisphereRadiationSettings settings;
  settings.num_azimuth = 32;
  settings.num_polar = 12;
  const auto setup = hemisphere_radiation_setup(settings);
  auto o = options_for(setup, {0.01});
  o.dofs = {RigidDof::heave};
  o.ramp_periods = 2.0;
  o.fit_periods = 2.0;
  const auto result = compute_diffraction(setup.body, setup.free_surface, o);
  const auto x = result.exciting_force[0][0];
  std::printf("ka 0.01: |X3|/(rho g pi a2) = %.4f, phase %.4f rad\n", std::abs(x) / kHeaveStatic,
              std::arg(x));
  EXPECT_GT(std::abs(x) / kHeaveStatic, 0.97);
  EXPECT_LT(std::abs(x) / kHeaveStatic, 1.005);
  EXPECT_LT(std::abs(std::arg(x)), 0.02);
}

TEST(DiffractionSolver, HeaveForceConvergesWithTheMesh) {
  // Refinement of body and free surface together (azimuth × polar 16 × 6, 32 × 12, 64 × 24) at
  // ka = 0.8 against Haskind(Hulme λ33 = 0.2899): the error must fall; observed order printed.
  std::vector<double> errors;
  const double omega = std::sqrt(0.8 * kGravity);
  const double haskind =
      haskind_exciting_force(RigidDof::heave, 0.2899 * kDensity * kVolume * omega, omega, kDensity, kGravity);
  for (const int level : {1, 2, 4}) {
    HemisphereRadiationSettings settings;
    settings.num_azimuth = 16 * level;
    settings.num_polar = 6 * level;
    const auto setup = hemisphere_radiation_setup(settings);
    auto o = options_for(setup, {0.8});
    o.dofs = {RigidDof::heave};
    const auto result = compute_diffraction(setup.body, setup.free_surface, o);
    errors.push_back(std::abs(std::abs(result.exciting_force[0][0]) / haskind - 1.0));
    std::printf("mesh %d x %d: |X3| error vs Haskind(Hulme) %.3f %%\n", 16 * level, 6 * level,
                100 * errors.back());
  }
  std::printf("observed orders %.2f, %.2f\n", std::log2(errors[0] / errors[1]),
              std::log2(errors[1] / errors[2]));
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  EXPECT_LT(errors[2], 0.01);
}

TEST(DiffractionSolver, HarmonicFitAndRamp) {
  // Exact for a sampled a cos ωt + b sin ωt + c + d t: X = a − ib.
  const double dt = 0.01, omega = 2.0;
  VectorX s(1001);
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double t = static_cast<double>(i) * dt;
    s[i] = 3.0 * std::cos(omega * t) - 2.0 * std::sin(omega * t) + 0.5 + 0.2 * t;
  }
  const auto x = harmonic_amplitude(s, dt, omega, 100, 1000);
  EXPECT_NEAR(x.real(), 3.0, 1e-10);
  EXPECT_NEAR(x.imag(), 2.0, 1e-10);
  EXPECT_DOUBLE_EQ(wave_ramp(-1.0, 5.0).value, 0.0);
  EXPECT_DOUBLE_EQ(wave_ramp(2.5, 5.0).value, 0.5);
  EXPECT_DOUBLE_EQ(wave_ramp(6.0, 5.0).value, 1.0);
  EXPECT_NEAR(wave_ramp(2.5, 5.0).rate, 0.5 * kPi / 5.0, 1e-12);
}

TEST(DiffractionSolver, MarcherWithoutSourceIsUnchangedAndBadOptionsNameTheKey) {
  HemisphereRadiationSettings settings;
  settings.num_azimuth = 16;
  settings.num_polar = 4;
  settings.free_surface_radius = 8.0;
  const auto setup = hemisphere_radiation_setup(settings);
  const BoundaryProblem problem(setup.body, setup.free_surface,
                                Symmetry{Parity::even, Parity::even, Parity::none}, BoundaryProblemOptions{});
  FreeSurfaceMarcher marcher(problem, FreeSurfaceMarcherOptions{0.02});
  VectorX zeta = VectorX::LinSpaced(problem.num_free_surface(), 0.0, 0.01);
  marcher.initialize(zeta, VectorX::Zero(problem.num_free_surface()));
  const auto a = marcher.compute();
  const auto b = marcher.compute(VectorX());
  EXPECT_EQ((a.elevation - b.elevation).cwiseAbs().maxCoeff(), 0.0);  // bit-identical
  EXPECT_EQ((a.potential - b.potential).cwiseAbs().maxCoeff(), 0.0);
  // A source s adds Δt·s/(1 + νΔt) to ζ (ν = 0 here).
  const VectorX source = VectorX::Constant(problem.num_free_surface(), 0.3);
  const auto c = marcher.compute(source);
  EXPECT_NEAR((c.elevation - a.elevation).maxCoeff(), 0.02 * 0.3, 1e-15);

  auto o = options_for(setup, {-1.0});
  try {
    (void)compute_diffraction(setup.body, setup.free_surface, o);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waves.frequencies"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydroflex::rankine
