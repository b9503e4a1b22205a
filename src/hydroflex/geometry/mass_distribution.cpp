/// @file
/// Mass distributions: totals, mass matrices, cuts, CSV reader and the hydrostatic check.
#include "hydroflex/geometry/mass_distribution.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "hydroflex/core/number_table.hpp"

namespace hydroflex::geometry {

core::MatrixX rigid_mass_matrix(double mass, const Vec3& cog, const Eigen::Matrix3d& inertia_about_cog,
                                const Vec3& reference) {
  const Vec3 r = cog - reference;
  Eigen::Matrix3d cross;  // [r]×
  cross << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  core::MatrixX m = core::MatrixX::Zero(6, 6);
  m.topLeftCorner(3, 3) = mass * Eigen::Matrix3d::Identity();
  // Momentum m(v + ω × r) = m(v − [r]× ω); angular momentum about the reference r × m v + (I_G + …) ω.
  m.topRightCorner(3, 3) = -mass * cross;
  m.bottomLeftCorner(3, 3) = mass * cross;
  m.bottomRightCorner(3, 3) =
      inertia_about_cog + mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return m;
}

MassDistribution::MassDistribution(std::vector<MassElement> elements, std::string source)
    : elements_(std::move(elements)), source_(std::move(source)) {
  std::vector<core::InputProblem> problems;
  if (elements_.empty())
    problems.push_back({source_, 0, 0, "", "expected at least one mass element, found none"});
  for (const MassElement& e : elements_) {
    const std::string name = e.label.empty() ? std::string("element") : e.label;
    if (!std::isfinite(e.mass) || e.mass <= 0.0) {
      problems.push_back(
          {source_, 0, 0, name, fmt::format("expected a positive finite mass (kg), found {}", e.mass)});
    }
    if (!e.centre_of_gravity.allFinite())
      problems.push_back({source_, 0, 0, name, "expected a finite centre of gravity, found NaN or infinity"});
    const bool symmetric = (e.inertia - e.inertia.transpose()).norm() <= 1e-12 * (1.0 + e.inertia.norm());
    if (!e.inertia.allFinite() || !symmetric) {
      problems.push_back({source_, 0, 0, name, "expected a finite symmetric inertia tensor"});
    } else {
      const Eigen::Vector3d eigen = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(e.inertia).eigenvalues();
      if (eigen.minCoeff() < -1e-12 * (1.0 + eigen.cwiseAbs().maxCoeff())) {
        problems.push_back({source_, 0, 0, name,
                            fmt::format("expected a positive semi-definite inertia tensor (kg m²), found "
                                        "principal values {:.6g}, {:.6g}, {:.6g}",
                                        eigen(0), eigen(1), eigen(2))});
      }
    }
  }
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

MassDistribution MassDistribution::lumped(double mass, const Vec3& cog, const Vec3& radii_of_gyration) {
  MassElement e;
  e.label = "mass";
  e.mass = mass;
  e.centre_of_gravity = cog;
  e.inertia = mass * radii_of_gyration.cwiseAbs2().asDiagonal();
  return MassDistribution({e});
}

double MassDistribution::total_mass() const {
  double m = 0.0;
  for (const MassElement& e : elements_) m += e.mass;
  return m;
}

Vec3 MassDistribution::centre_of_gravity() const {
  Vec3 moment = Vec3::Zero();
  for (const MassElement& e : elements_) moment += e.mass * e.centre_of_gravity;
  return moment / total_mass();
}

core::MatrixX MassDistribution::mass_matrix(const Vec3& reference) const {
  core::MatrixX m = core::MatrixX::Zero(6, 6);
  for (const MassElement& e : elements_)
    m += rigid_mass_matrix(e.mass, e.centre_of_gravity, e.inertia, reference);
  return m;
}

MassPart MassDistribution::forward_of(double cut_x) const {
  MassPart part;
  Vec3 moment = Vec3::Zero();
  for (const MassElement& e : elements_) {
    if (e.centre_of_gravity.x() <= cut_x) continue;
    part.mass += e.mass;
    moment += e.mass * e.centre_of_gravity;
    ++part.num_elements;
  }
  if (part.mass > 0.0) part.centre_of_gravity = moment / part.mass;
  return part;
}

MassDistribution MassDistribution::translated(const Vec3& offset) const {
  MassDistribution copy = *this;
  for (MassElement& e : copy.elements_) {
    e.centre_of_gravity += offset;
    e.x_fore += offset.x();
  }
  return copy;
}

MassDistribution MassDistribution::in_ship_frame(double waterline_z, Vec3* offset) const {
  const Vec3 cog = centre_of_gravity();
  const Vec3 shift(-cog.x(), -cog.y(), -waterline_z);
  if (offset != nullptr) *offset = shift;
  return translated(shift);
}

MassDistribution read_mass_distribution(const std::filesystem::path& csv) {
  const core::NumberTable table = core::read_number_table(csv, {"segment"});
  (void)table.column("segment");  // required: the labels in messages
  const std::size_t mass = table.column("mass_kg");
  const std::size_t x = table.column("x_cog_m");
  const std::size_t y = table.column("y_cog_m");
  const std::size_t z = table.column("z_cog_m");
  const std::size_t ixx = table.column("Ixx");
  const std::size_t iyy = table.column("Iyy");
  const std::size_t izz = table.column("Izz");
  const std::size_t ixz = table.column("Ixz");
  std::size_t connection = table.columns.size();
  for (std::size_t i = 0; i < table.columns.size(); ++i)
    if (table.columns[i] == "x_connection_m") connection = i;
  const std::size_t needed = std::max({mass, x, y, z, ixx, iyy, izz, ixz}) + 1;
  std::vector<core::InputProblem> problems;
  std::vector<MassElement> elements;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    const int line = table.line_numbers[r];
    if (row.size() < needed) {
      problems.push_back({table.source, line, 0, "",
                          fmt::format("expected at least {} cells, found {}", needed, row.size())});
      continue;
    }
    MassElement e;
    e.label = table.text[r][0];
    e.mass = row[mass];
    e.centre_of_gravity = Vec3(row[x], row[y], row[z]);
    e.inertia << row[ixx], 0.0, row[ixz], 0.0, row[iyy], 0.0, row[ixz], 0.0, row[izz];
    if (connection < row.size()) e.x_fore = row[connection];
    const auto bad = [&](std::size_t column, const char* expected) {
      problems.push_back({table.source, line, static_cast<int>(column) + 1, table.columns[column],
                          fmt::format("expected {}, found {}", expected, row[column])});
    };
    if (!std::isfinite(e.mass) || e.mass <= 0.0) bad(mass, "a positive mass (kg)");
    for (const std::size_t c : {x, y, z, ixz})
      if (!std::isfinite(row[c])) bad(c, "a finite number");
    for (const std::size_t c : {ixx, iyy, izz})
      if (!std::isfinite(row[c]) || row[c] < 0.0) bad(c, "a non-negative moment of inertia (kg m²)");
    elements.push_back(e);
  }
  if (elements.empty() && problems.empty())
    problems.push_back({table.source, 0, 0, "", "expected at least one mass row, found none"});
  if (!problems.empty()) throw core::InputError(std::move(problems));
  return MassDistribution(std::move(elements), table.source);
}

std::vector<core::InputProblem> check_against_hydrostatics(const MassDistribution& masses,
                                                           const Hydrostatics& hydrostatics,
                                                           const std::string& key_path, double tolerance) {
  std::vector<core::InputProblem> problems;
  const double m = masses.total_mass();
  const double displacement = hydrostatics.displacement_mass;
  const double mass_error = (m - displacement) / displacement;
  if (std::abs(mass_error) > tolerance) {
    problems.push_back(
        {masses.source(), 0, 0, key_path,
         fmt::format("expected a total mass within {:.3g} % of the displacement ρ∇ = {:.6g} kg of the hull "
                     "at its floating position, found {:.6g} kg ({:+.3g} %)",
                     100.0 * tolerance, displacement, m, 100.0 * mass_error)});
  }
  const double x_g = masses.centre_of_gravity().x();
  const double x_b = hydrostatics.centre_of_buoyancy.x();
  const double length = hydrostatics.waterline_length;
  const double lever_error = (x_g - x_b) / length;
  if (std::abs(lever_error) > tolerance) {
    problems.push_back(
        {masses.source(), 0, 0, key_path,
         fmt::format(
             "expected the centre of gravity within {:.3g} % of the waterline length ({:.6g} m) of the "
             "centre of buoyancy x_B = {:.6g} m (no trim moment), found x_G = {:.6g} m ({:+.3g} % of L)",
             100.0 * tolerance, length, x_b, x_g, 100.0 * lever_error)});
  }
  return problems;
}

}  // namespace hydroflex::geometry
