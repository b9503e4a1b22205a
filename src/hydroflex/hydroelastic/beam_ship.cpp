/// @file
/// The flexible ship in the beam's nodal coordinates (Variant A), stepped with the Rankine flow.
#include "hydroflex/hydroelastic/beam_ship.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <utility>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/coupling/aitken_relaxation.hpp"
#include "hydroflex/structure/sectional_loads.hpp"

namespace hydroflex::hydroelastic {

using core::MatrixX;
using core::VectorX;
using structure::BeamDof;

namespace {

/// The symmetric part of a square matrix.
MatrixX symmetric(const MatrixX& a) { return 0.5 * (a + a.transpose()); }

/// The beam's shape functions at a point, shared by the nodal fields (nodal_body_modes): the same
/// interpolation as BeamDisplacementField, whose values for a unit nodal vector are a single shape
/// function (the other terms vanish exactly).
class NodalShapes {
 public:
  explicit NodalShapes(const structure::TimoshenkoBeam& beam) : id_(next_id()) {
    for (std::size_t i = 0; i < beam.num_nodes(); ++i) {
      x_.push_back(beam.node_x()[i]);
      z_na_.push_back(beam.node_neutral_axis_z(i));
    }
  }
  /// At a point: inside the beam the element e and the local shape functions of its two nodes;
  /// beyond an end (`end`) the end node's linear continuation.
  struct Local {
    core::Vec3 point = core::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    bool end = false;
    std::size_t node = 0;                       ///< the element's first node, or the end node
    double offset = 0.0;                        ///< beyond an end: x − x_end
    std::array<double, 2> w{}, dw{};            ///< Hermite w of the nodes' w (h1, h3) and derivatives
    std::array<double, 2> w_beta{}, dw_beta{};  ///< Hermite w of the nodes' β (h2, h4)
    std::array<double, 2> linear{}, dlinear{};  ///< 1 − s, s and their x-derivatives
    double z_na = 0.0;
  };
  [[nodiscard]] const Local& at(const core::Vec3& p) const {
    // One cache per thread (the pressure loops run in parallel), keyed by the object and the point.
    thread_local std::uint64_t owner = 0;
    thread_local Local cache;
    if (owner == id_ && cache.point == p) return cache;
    owner = id_;
    cache = evaluate(p);
    return cache;
  }

 private:
  static std::uint64_t next_id() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
  }
  [[nodiscard]] Local evaluate(const core::Vec3& p) const {
    Local r;
    r.point = p;
    const double x = p.x();
    const std::size_t n = x_.size();
    if (x <= x_.front() || x >= x_.back()) {
      r.end = true;
      r.node = x <= x_.front() ? 0 : n - 1;
      r.offset = x - x_[r.node];
      r.z_na = z_na_[r.node];
      return r;
    }
    const auto it = std::upper_bound(x_.begin(), x_.end(), x);
    const auto e = static_cast<std::size_t>(it - x_.begin()) - 1;
    const double length = x_[e + 1] - x_[e];
    const double s = (x - x_[e]) / length;
    r.node = e;
    r.w = {1.0 - 3.0 * s * s + 2.0 * s * s * s, 3.0 * s * s - 2.0 * s * s * s};
    r.w_beta = {length * (s - 2.0 * s * s + s * s * s), length * (-s * s + s * s * s)};
    r.dw = {(-6.0 * s + 6.0 * s * s) / length, (6.0 * s - 6.0 * s * s) / length};
    r.dw_beta = {1.0 - 4.0 * s + 3.0 * s * s, -2.0 * s + 3.0 * s * s};
    r.linear = {1.0 - s, s};
    r.dlinear = {-1.0 / length, 1.0 / length};
    r.z_na = (1.0 - s) * z_na_[e] + s * z_na_[e + 1];
    return r;
  }
  std::uint64_t id_;
  std::vector<double> x_, z_na_;
};

}  // namespace

std::vector<rankine::BodyMode> nodal_body_modes(const structure::TimoshenkoBeam& beam,
                                                const std::vector<int>& dofs) {
  if (!beam.dof_modelled(BeamDof::w)) {
    throw core::InputError("", 0, "beam.sections",
                           "the coupled run needs vertical bending: give the vertical bending stiffness");
  }
  const auto shapes = std::make_shared<const NodalShapes>(beam);
  std::vector<rankine::BodyMode> modes;
  for (const int k : dofs) {
    std::size_t node = beam.num_nodes();
    BeamDof family = BeamDof::w;
    for (std::size_t i = 0; i < beam.num_nodes() && node == beam.num_nodes(); ++i) {
      for (const auto f : {BeamDof::u, BeamDof::w, BeamDof::theta_y}) {
        if (beam.dof_index(i, f) == k) {
          node = i;
          family = f;
        }
      }
    }
    HYDROFLEX_VERIFY(node < beam.num_nodes(), "beam DOF " << k << " is not a vertical-plane nodal DOF");
    // Which of the element's two nodes this is at a point (−1: neither).
    const auto local_node = [node](const NodalShapes::Local& l) -> int {
      if (l.end) return l.node == node ? 0 : -1;
      if (l.node == node) return 0;
      if (l.node + 1 == node) return 1;
      return -1;
    };
    rankine::BodyMode::Displacement displacement;
    rankine::BodyMode::DisplacementGradient gradient;
    switch (family) {
      case BeamDof::w:
        displacement = [shapes, local_node](const Vec3& p) {
          const auto& l = shapes->at(p);
          const int a = local_node(l);
          if (a < 0) return Vec3(Vec3::Zero());
          return Vec3(0.0, 0.0, l.end ? 1.0 : l.w[static_cast<std::size_t>(a)]);
        };
        gradient = [shapes, local_node](const Vec3& p) {
          const auto& l = shapes->at(p);
          Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
          const int a = local_node(l);
          if (a >= 0 && !l.end) j(2, 0) = l.dw[static_cast<std::size_t>(a)];
          return j;
        };
        break;
      case BeamDof::theta_y:  // β = −θy carries the Hermite slope; θy the section rotation
        displacement = [shapes, local_node](const Vec3& p) {
          const auto& l = shapes->at(p);
          const int a = local_node(l);
          if (a < 0) return Vec3(Vec3::Zero());
          if (l.end) return Vec3(p.z() - l.z_na, 0.0, -l.offset);
          const auto i = static_cast<std::size_t>(a);
          return Vec3(l.linear[i] * (p.z() - l.z_na), 0.0, -l.w_beta[i]);
        };
        gradient = [shapes, local_node](const Vec3& p) {
          const auto& l = shapes->at(p);
          Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
          const int a = local_node(l);
          if (a < 0) return j;
          if (l.end) {
            j(0, 2) = 1.0;
            j(2, 0) = -1.0;
            return j;
          }
          const auto i = static_cast<std::size_t>(a);
          j(0, 0) = l.dlinear[i] * (p.z() - l.z_na);
          j(0, 2) = l.linear[i];
          j(2, 0) = -l.dw_beta[i];
          return j;
        };
        break;
      default:  // u
        displacement = [shapes, local_node](const Vec3& p) {
          const auto& l = shapes->at(p);
          const int a = local_node(l);
          if (a < 0) return Vec3(Vec3::Zero());
          return Vec3(l.end ? 1.0 : l.linear[static_cast<std::size_t>(a)], 0.0, 0.0);
        };
        gradient = [shapes, local_node](const Vec3& p) {
          const auto& l = shapes->at(p);
          Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
          const int a = local_node(l);
          if (a >= 0 && !l.end) j(0, 0) = l.dlinear[static_cast<std::size_t>(a)];
          return j;
        };
        break;
    }
    modes.emplace_back(fmt::format("{}@{:.6g}", structure::dof_name(family), beam.node_x()[node]),
                       rankine::DofParity{rankine::Parity::none, rankine::Parity::even},
                       std::move(displacement), std::move(gradient));
  }
  return modes;
}

BeamShip::BeamShip(const std::vector<rankine::Panel>& body_half,
                   const std::vector<rankine::Panel>& free_surface_half, const rankine::WaveRunOptions& flow,
                   const structure::TimoshenkoBeam& beam, const structure::DryModes& dry_modes,
                   BeamShipOptions options, const rankine::ShipFlow* shared_flow)
    : beam_(&beam),
      options_(std::move(options)),
      density_(flow.density),
      gravity_(flow.gravity),
      time_step_(flow.time_step) {
  if (flow.fore_aft_symmetric)
    throw core::InputError("", 0, "hull", "the flexible ship needs the half-body ship path (a hull file)");
  bool surge = false;
  for (const auto d : options_.rigid_dofs) {
    if (rankine::dof_parity(d).y_plane != rankine::Parity::even) {
      throw core::InputError("", 0, "dofs",
                             fmt::format("expected dofs of the vertical plane (surge, heave, pitch) with the "
                                         "beam's vertical-plane nodes, found {}",
                                         rankine::dof_name(d)));
    }
    surge = surge || d == rankine::RigidDof::surge;
  }
  if (!(options_.damping_ratio >= 0.0)) {
    throw core::InputError("", 0, "structure.damping_ratio",
                           fmt::format("expected >= 0, found {}", options_.damping_ratio));
  }
  if (options_.springs.size() > 0 && (options_.springs.rows() != 6 || options_.springs.cols() != 6))
    throw core::InputError("", 0, "springs", "expected a 6 x 6 matrix");
  if (!(options_.coupling_iterations >= 1)) {
    throw core::InputError("", 0, "coupling.iterations",
                           fmt::format("expected >= 1, found {}", options_.coupling_iterations));
  }
  if (!(options_.coupling_tolerance > 0.0)) {
    throw core::InputError("", 0, "coupling.tolerance",
                           fmt::format("expected > 0, found {}", options_.coupling_tolerance));
  }
  if (!beam.dof_modelled(BeamDof::w)) {
    throw core::InputError("", 0, "beam.sections",
                           "the coupled run needs vertical bending: give the vertical bending stiffness");
  }
  if (surge && !beam.dof_modelled(BeamDof::u)) {
    throw core::InputError(
        "", 0, "dofs", "surge with `model: beam` needs the beam's axial family (give the axial stiffness)");
  }
  // The beam must carry the wetted hull: beyond its ends the panels follow the continued end
  // section (rigidly, as in ModalShip), which is fair for a short overhang (a bulb beyond the
  // forward perpendicular, a transom) and not for a missing part of the ship: 3 % of its length.
  {
    const double x0 = beam.node_x().front(), x1 = beam.node_x().back(), slack = 0.03 * (x1 - x0);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : body_half) {
      lo = std::min(lo, p.centroid.x());
      hi = std::max(hi, p.centroid.x());
    }
    if (lo < x0 - slack || hi > x1 + slack) {
      throw core::InputError(
          "", 0, "structure.beam",
          fmt::format("expected the beam to cover the wetted hull: its panels lie in x = [{:.4g}, {:.4g}] m, "
                      "the beam's nodes in [{:.4g}, {:.4g}] m (ship frame); lengthen the beam",
                      lo, hi, x0, x1));
    }
  }
  const auto elastic = vertical_bending_modes(dry_modes, options_.elastic_modes);

  // The coordinates: the vertical-plane free DOFs of every node.
  std::vector<BeamDof> families;
  if (surge) families.push_back(BeamDof::u);
  families.push_back(BeamDof::w);
  families.push_back(BeamDof::theta_y);
  structure::DryModes unit;  // the unit nodal vectors, for girder_body_modes
  for (std::size_t node = 0; node < beam.num_nodes(); ++node) {
    for (const auto f : families) {
      const int k = beam.dof_index(node, f);
      if (k < 0) continue;
      dofs_.push_back(k);
      unit.kinds.push_back(fmt::format("{}@{:.6g}", structure::dof_name(f), beam.node_x()[node]));
    }
  }
  const auto n = static_cast<Eigen::Index>(dofs_.size());
  selection_ = MatrixX::Zero(static_cast<Eigen::Index>(beam.num_dofs()), n);
  for (Eigen::Index j = 0; j < n; ++j) selection_(dofs_[static_cast<std::size_t>(j)], j) = 1.0;
  unit.shapes = selection_;
  unit.angular_frequencies = VectorX::Zero(n);
  unit.rigid.assign(static_cast<std::size_t>(n), false);
  std::vector<std::size_t> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), std::size_t{0});
  std::vector<rankine::BodyMode> nodal = girder_body_modes(beam, unit, all);

  const MatrixX m_full(beam.mass()), k_full(beam.stiffness());
  mass_ = selection_.transpose() * m_full * selection_;
  stiffness_ = selection_.transpose() * k_full * selection_;
  // Structural damping D = M Φ diag(2ζω) Φᵀ M over the dry modes of (K, M) in these coordinates
  // (Φᵀ M Φ = 1): the ratio ζ on every elastic mode, none on the rigid ones (ω = 0).
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixX> dry(symmetric(stiffness_), symmetric(mass_));
  if (dry.info() != Eigen::Success)
    throw core::NumericalError("hydroelastic: the beam's dry eigenproblem (M not positive definite?) failed");
  const MatrixX& phi = dry.eigenvectors();
  // The rigid modes are the lowest eigenvalues, as many as the zero-energy rigid motions the
  // coordinates hold (surge, heave, pitch: rᵀKr at round-off of the largest stiffness/mass ratio, as
  // structure::compute_dry_modes tests them). Not a threshold on the eigenvalue relative to the
  // largest: a light backbone carrying point masses has local modes 10¹⁰ times stiffer than its
  // 2-node mode, which such a threshold would count as rigid and leave undamped.
  Eigen::Index num_zero = 0;
  {
    double lambda_scale = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (mass_(i, i) > 0.0) lambda_scale = std::max(lambda_scale, stiffness_(i, i) / mass_(i, i));
    // Restricted to the coordinates (a held DOF drops out: pitch without the axial family is the
    // rotation about the neutral axis, still strain-free).
    const MatrixX candidates =
        selection_.transpose() * rigid_beam_vectors(beam, {rankine::RigidDof::surge, rankine::RigidDof::heave,
                                                           rankine::RigidDof::pitch});
    for (Eigen::Index c = 0; c < candidates.cols(); ++c) {
      const VectorX r = candidates.col(c);
      const double kinetic = r.dot(mass_ * r);
      if (kinetic > 0.0 && r.dot(stiffness_ * r) < 1e-12 * lambda_scale * kinetic) ++num_zero;
    }
  }
  VectorX omega(n);
  for (Eigen::Index k = 0; k < n; ++k)
    omega[k] = k >= num_zero ? std::sqrt(std::max(dry.eigenvalues()[k], 0.0)) : 0.0;
  const MatrixX m_phi = mass_ * phi;
  damping_ = m_phi * (2.0 * options_.damping_ratio * omega).asDiagonal() * m_phi.transpose();

  // The output modes: the rigid motions and the retained dry modes in these coordinates.
  const auto nr = static_cast<Eigen::Index>(options_.rigid_dofs.size());
  const auto ne = static_cast<Eigen::Index>(elastic.size());
  const MatrixX rigid = selection_.transpose() * rigid_beam_vectors(beam, options_.rigid_dofs);
  shapes_.resize(n, nr + ne);
  shapes_.leftCols(nr) = rigid;
  dry_frequencies_.resize(ne);
  for (Eigen::Index k = 0; k < ne; ++k) {
    const auto index = static_cast<Eigen::Index>(elastic[static_cast<std::size_t>(k)]);
    shapes_.col(nr + k) = selection_.transpose() * dry_modes.shapes.col(index);
    dry_frequencies_[k] = dry_modes.angular_frequencies[index];
  }
  projection_ = (shapes_.transpose() * mass_ * shapes_).ldlt().solve(shapes_.transpose() * mass_);
  output_modes_ = rankine::rigid_body_modes(options_.rigid_dofs);
  for (auto& m : girder_body_modes(beam, dry_modes, elastic)) output_modes_.push_back(std::move(m));
  // The rigid part of a motion, R (Rᵀ M R)⁻¹ Rᵀ M, and the springs on it.
  const MatrixX rigid_mass = rigid.transpose() * mass_ * rigid;
  const MatrixX to_rigid =
      nr > 0 ? MatrixX(rigid_mass.ldlt().solve(rigid.transpose() * mass_)) : MatrixX(0, n);
  rigid_projection_ = rigid * to_rigid;
  rigid_ = rigid;
  to_rigid_ = to_rigid;
  springs_ = MatrixX::Zero(n, n);
  if (options_.springs.size() > 0 && nr > 0) {
    MatrixX s(nr, nr);
    for (Eigen::Index a = 0; a < nr; ++a) {
      for (Eigen::Index b = 0; b < nr; ++b) {
        s(a, b) =
            options_.springs(static_cast<Eigen::Index>(options_.rigid_dofs[static_cast<std::size_t>(a)]),
                             static_cast<Eigen::Index>(options_.rigid_dofs[static_cast<std::size_t>(b)]));
      }
    }
    springs_ = to_rigid.transpose() * s * to_rigid;
  }

  const auto masses = beam_mass_points(beam);
  restoring_ = generalized_restoring(body_half, nodal, masses, flow.density, flow.gravity);
  for (const double x : options_.cuts_x) {
    const std::size_t node = beam.nearest_node(x);
    for (auto& m : section_cut_modes(beam.node_x()[node], beam.node_neutral_axis_z(node)))
      cut_modes_.push_back(std::move(m));
  }
  cut_rows_.restoring =
      generalized_restoring(body_half, cut_modes_, nodal, masses, flow.density, flow.gravity);
  cut_rows_.inertia = cut_inertia_rows(beam, options_.cuts_x, selection_);
  flow_ = rankine::make_ship_flow(body_half, free_surface_half, std::move(nodal), flow, true, cut_modes_,
                                  shared_flow);

  MatrixX local_damping = flow_->local_damping();
  if (options_.antisymmetric_elastic_local_damping && local_damping.size() > 0 &&
      local_damping.cwiseAbs().maxCoeff() > 0.0) {
    // Tuck's theorem in the basis of the dry modes (Φ⁻¹ = Φᵀ M): only the rigid block keeps its
    // symmetric part (ModalShip does the same in its modes).
    MatrixX b = phi.transpose() * local_damping * phi;
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = i; j < n; ++j) {
        if (omega[i] == 0.0 && omega[j] == 0.0) continue;
        const double skew = 0.5 * (b(i, j) - b(j, i));
        b(i, j) = skew;
        b(j, i) = -skew;
      }
    }
    local_damping = m_phi * b * m_phi.transpose();
  }
  total_mass_ = mass_ + flow_->added_mass_infinite();
  total_damping_ = damping_ + local_damping;
  total_stiffness_ = stiffness_ + restoring_ + flow_->local_restoring() + springs_;
  const double dt = time_step_;
  effective_.compute(total_stiffness_ + (2.0 / dt) * total_damping_ + (4.0 / (dt * dt)) * total_mass_);
  start_inertia_.compute(total_mass_);

  // Wet frequencies of the output modes (see wet_frequencies()).
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixX> wet(symmetric(total_stiffness_),
                                                              symmetric(total_mass_));
  if (wet.info() != Eigen::Success)
    throw core::NumericalError("hydroelastic: the wet eigenproblem (M + a0 not positive definite?) failed");
  const auto no = nr + ne;
  const MatrixX modal_mass = shapes_.transpose() * total_mass_ * shapes_;
  wet_frequencies_ = VectorX::Zero(no);
  VectorX best = VectorX::Zero(no);
  for (Eigen::Index i = 0; i < n; ++i) {
    const VectorX c = projection_ * wet.eigenvectors().col(i);  // its kinetic energy is 1
    Eigen::Index dominant = 0;
    const double share = (c.array().square() * modal_mass.diagonal().array()).maxCoeff(&dominant);
    if (share > 0.5 && share > best[dominant]) {
      best[dominant] = share;
      wet_frequencies_[dominant] = std::sqrt(std::max(0.0, wet.eigenvalues()[i]));
    }
  }
  const MatrixX modal_b0 = shapes_.transpose() * flow_->local_damping() * shapes_;
  local_damping_ratios_ = VectorX::Zero(no);
  for (Eigen::Index m = 0; m < no; ++m) {
    const double w = wet_frequencies_[m];
    local_damping_ratios_[m] =
        w > 0.0 ? modal_b0(m, m) / (2.0 * w * modal_mass(m, m)) : std::numeric_limits<double>::quiet_NaN();
  }
  const double highest = no > 0 ? wet_frequencies_.maxCoeff() : 0.0;
  if (highest * dt > 2.0 * core::kPi / 20.0) {
    core::warn(
        "hydroelastic: {:.3g} steps per period of the highest output mode ({:.4g} Hz wet): its period is off "
        "by more than 0.8 % (the Newmark error (omega dt)^2/12); take at most {:.4g} s",
        2.0 * core::kPi / (highest * dt), highest / (2.0 * core::kPi), 2.0 * core::kPi / (20.0 * highest));
  }
}

BeamShip::~BeamShip() = default;

MatrixX BeamShip::modal_added_mass() const {
  return shapes_.transpose() * flow_->added_mass_infinite() * shapes_;
}

VectorX BeamShip::beam_vector(const VectorX& u) const { return selection_ * u; }

void BeamShip::use_nonlinear_loads(const geometry::HullMesh& hull, const waves::IncidentWave* wave,
                                   rankine::CrestStretching stretching) {
  HYDROFLEX_VERIFY(state_.displacement.size() == 0, "use_nonlinear_loads after start()");
  ModalNonlinearOptions o;
  o.density = density_;
  o.gravity = gravity_;
  o.stretching = stretching;
  std::vector<rankine::BodyMode> modes = rankine::rigid_body_modes(options_.rigid_dofs);
  for (auto& m : nodal_body_modes(*beam_, dofs_)) modes.push_back(std::move(m));
  nonlinear_ = std::make_unique<ModalNonlinearLoads>(hull, std::move(modes), num_rigid(), cut_modes_,
                                                     beam_mass_points(*beam_), wave, o);
  // C u is now inside the nonlinear loads (on the coordinates and on the cut modes).
  total_stiffness_ = stiffness_ + flow_->local_restoring() + springs_;
  const double dt = time_step_;
  effective_.compute(total_stiffness_ + (2.0 / dt) * total_damping_ + (4.0 / (dt * dt)) * total_mass_);
  cut_rows_.restoring.setZero();
}

VectorX BeamShip::nonlinear_coordinates(const VectorX& u) const {
  const VectorX r = to_rigid_ * u;
  VectorX q(r.size() + u.size());
  q << r, u - rigid_ * r;
  return q;
}

Vec3 BeamShip::displacement(const VectorX& u, const Vec3& point) const {
  Vec3 d = Vec3::Zero();
  const auto& nodal = flow_->modes();
  for (std::size_t k = 0; k < nodal.size(); ++k)
    d += u[static_cast<Eigen::Index>(k)] * nodal[k].displacement(point);
  return d;
}

Vec3 BeamShip::rigid_displacement(const VectorX& u, const Vec3& point) const {
  const VectorX r = to_rigid_ * u;
  Vec3 d = Vec3::Zero();
  for (std::size_t k = 0; k < options_.rigid_dofs.size(); ++k)
    d += r[static_cast<Eigen::Index>(k)] * output_modes_[k].displacement(point);
  return d;
}

void BeamShip::fluid_forces(double time, const VectorX& u, const VectorX& flow_force,
                            const VectorX& flow_froude_krylov, const VectorX& load_force,
                            const VectorX& load_froude_krylov, VectorX& force, VectorX& cut_force) const {
  if (!nonlinear_) {
    force = flow_force;
    cut_force = load_force;
    return;
  }
  const auto nl = nonlinear_->compute(time, nonlinear_coordinates(u));
  force = flow_force - flow_froude_krylov + nl.modal_force.tail(u.size());
  cut_force = load_force - load_froude_krylov + nl.cut_force;
}

void BeamShip::start(Eigen::Index frequency, const VectorX& q0, const VectorX& v0,
                     const ModalLoad& external) {
  flow_->start(frequency);
  begin(q0, v0, external);
}

void BeamShip::start_sea(const VectorX& q0, const VectorX& v0, const ModalLoad& external) {
  flow_->start_sea();
  begin(q0, v0, external);
}

void BeamShip::begin(const VectorX& q0, const VectorX& v0, const ModalLoad& external) {
  const auto n = static_cast<Eigen::Index>(dofs_.size());
  const Eigen::Index no = shapes_.cols();
  HYDROFLEX_VERIFY(q0.size() == 0 || q0.size() == no, "initial q of " << q0.size() << " modes");
  HYDROFLEX_VERIFY(v0.size() == 0 || v0.size() == no, "initial v of " << v0.size() << " modes");
  state_ = State{};
  state_.displacement = q0.size() > 0 ? VectorX(shapes_ * q0) : VectorX::Zero(n);
  state_.velocity = v0.size() > 0 ? VectorX(shapes_ * v0) : VectorX::Zero(n);
  VectorX force;
  fluid_forces(0.0, state_.displacement, flow_->force(), flow_->froude_krylov_force(), flow_->load_force(),
               flow_->load_froude_krylov_force(), force, state_.load_force);
  if (external) force += external(0.0, state_.displacement, state_.velocity, VectorX::Zero(n));
  state_.acceleration =
      start_inertia_.solve(force - total_damping_ * state_.velocity - total_stiffness_ * state_.displacement);
  state_.previous_acceleration = state_.acceleration;
}

void BeamShip::from_displacement(const VectorX& u, State& next) const {
  const double dt = time_step_;
  const State& s = state_;
  next.acceleration = (4.0 / (dt * dt)) * (u - s.displacement) - (4.0 / dt) * s.velocity - s.acceleration;
  next.velocity = s.velocity + 0.5 * dt * (s.acceleration + next.acceleration);
  next.displacement = u;
}

BeamShip::Step BeamShip::compute(const ModalLoad& external) const {
  const double dt = time_step_;
  const State& s = state_;
  // The committed state's part of the Newmark right-hand side (γ = ½, β = ¼).
  const VectorX history =
      total_mass_ * ((4.0 / (dt * dt)) * s.displacement + (4.0 / dt) * s.velocity + s.acceleration) +
      total_damping_ * ((2.0 / dt) * s.displacement + s.velocity);
  // Predictor: the Newmark displacement of the extrapolated acceleration 2ü^n − ü^{n−1}.
  VectorX trial =
      s.displacement + dt * s.velocity + 0.25 * dt * dt * (3.0 * s.acceleration - s.previous_acceleration);
  coupling::AitkenRelaxation relaxation(1.0, true);
  relaxation.begin_step();
  Step step;
  State& next = step.state;
  for (int it = 1;; ++it) {
    from_displacement(trial, next);
    VectorX v_mid = 0.5 * (s.velocity + next.velocity);
    VectorX q_mid = 0.5 * (s.displacement + next.displacement);
    if (!options_.elastic_wave_radiation) {
      v_mid = rigid_projection_ * v_mid;
      q_mid = rigid_projection_ * q_mid;
    }
    step.flow = flow_->compute(v_mid, q_mid);
    VectorX force;
    fluid_forces(step.flow.time, next.displacement, step.flow.force, step.flow.froude_krylov_force,
                 step.flow.load_force, step.flow.load_froude_krylov_force, force, next.load_force);
    if (external) force += external(step.flow.time, next.displacement, next.velocity, next.acceleration);
    const VectorX solved = effective_.solve(force + history);
    const VectorX residual = solved - trial;
    step.iterations = it;
    step.residual = residual.norm() / std::max(solved.norm(), std::numeric_limits<double>::min());
    step.converged = step.residual <= options_.coupling_tolerance;
    if (step.converged || it >= options_.coupling_iterations || !std::isfinite(step.residual)) {
      from_displacement(solved, next);
      break;
    }
    trial = relaxation.next(trial, residual);
  }
  next.time = step.flow.time;
  next.previous_acceleration = s.acceleration;
  next.step = s.step + 1;
  if (!(step.residual < 1.0) || !next.displacement.allFinite() || !next.velocity.allFinite()) {
    const VectorX q = modal_coordinates(next.displacement);
    const std::vector<double> modal(q.data(), q.data() + q.size());
    double w = 0.0, theta = 0.0;
    for (std::size_t j = 0; j < dofs_.size(); ++j) {
      const double value = std::abs(next.displacement[static_cast<Eigen::Index>(j)]);
      if (flow_->modes()[j].name().rfind("w@", 0) == 0) w = std::max(w, value);
      if (flow_->modes()[j].name().rfind("theta_y@", 0) == 0) theta = std::max(theta, value);
    }
    throw core::NumericalError(fmt::format(
        "hydroelastic (model: beam): the fixed-point iteration diverged at step {} (t = {:.6g} s): relative "
        "change of the displacement {:.3g} after {} iterations (coupling.iterations, coupling.tolerance); "
        "the "
        "state at the last iterate: max |w| {:.4g} m, max |theta_y| {:.4g} rad, modal coordinates [{:.4g}]",
        next.step, next.time, step.residual, step.iterations, w, theta, fmt::join(modal, ", ")));
  }
  return step;
}

void BeamShip::commit(Step step) {
  flow_->commit(std::move(step.flow));
  state_ = std::move(step.state);
}

void BeamShip::append_state(core::StateWriter& out) const {
  out.put(state_.time);
  out.put(static_cast<double>(state_.step));
  out.put(state_.displacement);
  out.put(state_.velocity);
  out.put(state_.acceleration);
  out.put(state_.previous_acceleration);
  out.put(state_.load_force);
  flow_->append_state(out);
}

void BeamShip::restore_state(core::StateReader& in) {
  const auto n = static_cast<Eigen::Index>(dofs_.size());
  State s;
  s.time = in.get();
  s.step = static_cast<long long>(in.get());
  s.displacement = in.get_vector(n);
  s.velocity = in.get_vector(n);
  s.acceleration = in.get_vector(n);
  s.previous_acceleration = in.get_vector(n);
  s.load_force = in.get_vector(static_cast<Eigen::Index>(cut_modes_.size()));
  flow_->restore_state(in);
  state_ = std::move(s);
}

double BeamShip::mode_deflection(std::size_t mode, double x) const {
  return output_modes_[mode].displacement(Vec3(x, 0.0, 0.0)).z();
}

std::vector<CutLoads> BeamShip::section_loads(const State& s, const VectorX& external) const {
  VectorX g =
      rankine::load_mode_forces(*flow_, cut_rows_, s.load_force, s.displacement, s.velocity, s.acceleration);
  if (external.size() > 0) g += external;
  std::vector<CutLoads> loads;  // two generalised forces per cut: shear, bending
  for (Eigen::Index c = 0; c + 1 < g.size(); c += 2) loads.push_back({g[c], g[c + 1]});
  return loads;
}

double BeamShip::vertical_bending_moment(const VectorX& u, std::size_t cut_node) const {
  const VectorX x = beam_vector(u), zero = VectorX::Zero(x.size());
  return structure::beam_section_loads_from_element_forces(*beam_, {x, zero, zero, zero, {}}, cut_node)
      .vertical_bending_moment();
}

BeamShipPairStep compute_ship_pair(const BeamShip& first, const ModalLoad& first_load,
                                   const BeamShip* second) {
  BeamShipPairStep pair{first.compute(first_load), std::nullopt};
  if (second != nullptr) {
    pair.second.emplace(second->compute());
    // The next step's free-surface product of both ships, in one pass when they are twins.
    rankine::ShipFlow::form_normal_derivatives(
        {{&first.flow(), &pair.first.flow}, {&second->flow(), &pair.second->flow}});
  }
  return pair;
}

}  // namespace hydroflex::hydroelastic
