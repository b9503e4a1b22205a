/// @file
/// Weakly nonlinear Froude–Krylov and restoring on the deformed hull, projected on the modes.
#include "hydroflex/hydroelastic/modal_nonlinear_loads.hpp"

#include <array>
#include <utility>

#include "hydroflex/core/error.hpp"

namespace hydroflex::hydroelastic {

namespace {

rankine::NonlinearFroudeKrylovOptions integral_options(const ModalNonlinearOptions& o) {
  rankine::NonlinearFroudeKrylovOptions n;
  n.density = o.density;
  n.gravity = o.gravity;
  n.stretching = o.stretching;
  return n;
}

}  // namespace

ModalNonlinearLoads::ModalNonlinearLoads(const geometry::HullMesh& hull, std::vector<rankine::BodyMode> modes,
                                         std::size_t num_rigid, std::vector<rankine::BodyMode> cut_modes,
                                         std::vector<MassPoint> masses, const waves::IncidentWave* wave,
                                         const ModalNonlinearOptions& options)
    : integral_(hull, integral_options(options)),
      num_modes_(modes.size()),
      num_rigid_(num_rigid),
      masses_(std::move(masses)),
      wave_(wave),
      gravity_(options.gravity) {
  HYDROFLEX_VERIFY(num_rigid_ <= num_modes_, "rigid modes " << num_rigid_ << " of " << num_modes_);
  for (std::size_t k = 0; k < num_rigid_; ++k) {
    const auto dof = modes[k].rigid_dof();
    HYDROFLEX_VERIFY(dof.has_value(), "mode " << modes[k].name() << " is not a rigid dof");
    rigid_index_.push_back(static_cast<std::size_t>(*dof));
  }
  all_modes_ = std::move(modes);
  for (auto& m : cut_modes) all_modes_.push_back(std::move(m));
  still_water_ = total(0.0, core::VectorX::Zero(static_cast<Eigen::Index>(num_modes_)), true);
}

ModalNonlinearLoads::Result ModalNonlinearLoads::total(double time, const core::VectorX& q, bool calm) const {
  HYDROFLEX_VERIFY(q.size() == static_cast<Eigen::Index>(num_modes_),
                   "q of " << q.size() << " modes for " << num_modes_);
  std::array<double, 6> motions{};
  for (std::size_t k = 0; k < num_rigid_; ++k) motions[rigid_index_[k]] += q[static_cast<Eigen::Index>(k)];
  const auto deflection = [&](const Vec3& x) {
    Vec3 d = Vec3::Zero();
    for (std::size_t k = num_rigid_; k < num_modes_; ++k)
      d += q[static_cast<Eigen::Index>(k)] * all_modes_[k].displacement(x);
    return d;
  };
  integral_.compute(motions, deflection, all_modes_, time, calm ? nullptr : wave_, loads_);
  // The weight of the moved mass points.
  const geometry::RigidTransform pose = geometry::RigidTransform::from_motions(motions);
  core::VectorX g = loads_.modal_force;
  for (const auto& m : masses_) {
    const Vec3 x = pose.apply(m.position + deflection(m.position));
    for (std::size_t j = 0; j < all_modes_.size(); ++j)
      g[static_cast<Eigen::Index>(j)] -= gravity_ * m.mass * all_modes_[j].displacement(x).z();
  }
  Result r;
  r.modal_force = g.head(static_cast<Eigen::Index>(num_modes_));
  r.cut_force = g.tail(static_cast<Eigen::Index>(all_modes_.size() - num_modes_));
  r.wetted_area = loads_.wetted_area;
  return r;
}

ModalNonlinearLoads::Result ModalNonlinearLoads::compute(double time, const core::VectorX& q) const {
  Result r = total(time, q);
  r.modal_force -= still_water_.modal_force;
  r.cut_force -= still_water_.cut_force;
  return r;
}

}  // namespace hydroflex::hydroelastic
