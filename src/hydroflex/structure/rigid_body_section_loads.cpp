/// @file
/// Rigid-body sectional loads by force summation.
#include "hydroflex/structure/rigid_body_section_loads.hpp"

#include <fmt/format.h>

#include <cmath>

#include "hydroflex/core/error.hpp"

namespace hydroflex::structure {

using core::Vec3;

RigidBodySectionLoads::RigidBodySectionLoads(geometry::MassDistribution masses, SectionCuts cuts,
                                             double gravity)
    : masses_(std::move(masses)), cuts_(std::move(cuts)), gravity_(gravity) {
  std::vector<core::InputProblem> problems;
  if (cuts_.x.empty())
    problems.push_back({"", 0, 0, "sectional_loads.cuts_x", "expected at least one cut, found none"});
  for (std::size_t i = 0; i < cuts_.x.size(); ++i)
    if (!std::isfinite(cuts_.x[i]))
      problems.push_back({"", 0, 0, fmt::format("sectional_loads.cuts_x[{}]", i), "expected a finite x (m)"});
  if (!std::isfinite(cuts_.reference_z))
    problems.push_back({"", 0, 0, "sectional_loads.reference_z", "expected a finite height (m)"});
  if (!(gravity_ > 0.0)) problems.push_back({"", 0, 0, "gravity", "expected a positive gravity (m/s²)"});
  if (!problems.empty()) throw core::InputError(std::move(problems));
}

void RigidBodySectionLoads::append_mass_loads(const RigidBodyAcceleration& state,
                                              std::vector<PointLoad>& loads) const {
  const auto& a = state.acceleration;
  const Vec3 linear(a[0], a[1], a[2]);
  const Vec3 angular(a[3], a[4], a[5]);
  const Eigen::Matrix3d& rotation = state.pose.rotation;
  const Vec3 origin = state.pose.apply(Vec3::Zero());
  for (const geometry::MassElement& e : masses_.elements()) {
    const Vec3 position = state.pose.apply(e.centre_of_gravity);
    const Vec3 acceleration = linear + angular.cross(position - origin);
    const Eigen::Matrix3d inertia = rotation * e.inertia * rotation.transpose();
    PointLoad load;
    load.position = position;
    load.force = -e.mass * (acceleration + Vec3(0.0, 0.0, gravity_));
    load.moment = -(inertia * angular);
    loads.push_back(load);
  }
}

void RigidBodySectionLoads::compute(const RigidBodyAcceleration& state,
                                    std::span<const PointLoad> pressure_loads,
                                    std::vector<SectionLoads>& out) const {
  workspace_.clear();
  append_mass_loads(state, workspace_);
  workspace_.insert(workspace_.end(), pressure_loads.begin(), pressure_loads.end());
  out.resize(cuts_.x.size());
  for (std::size_t i = 0; i < cuts_.x.size(); ++i)
    out[i] =
        section_loads_by_force_summation(workspace_, cuts_.x[i], Vec3(cuts_.x[i], 0.0, cuts_.reference_z));
}

std::vector<SectionLoads> RigidBodySectionLoads::compute(const RigidBodyAcceleration& state,
                                                         std::span<const PointLoad> pressure_loads) const {
  std::vector<SectionLoads> out;
  compute(state, pressure_loads, out);
  return out;
}

}  // namespace hydroflex::structure
