/// @file
/// Sectional-load hinge modes of a rigid ship and their structural rows.
#include "hydroflex/hydroelastic/cut_loads.hpp"

#include "hydroflex/hydroelastic/generalized_restoring.hpp"
#include "hydroflex/hydroelastic/girder_modes.hpp"

namespace hydroflex::hydroelastic {

RigidCutLoadModes rigid_section_cut_modes(const std::vector<rankine::Panel>& body_half,
                                          const std::vector<double>& cuts_x, double z_reference,
                                          const geometry::MassDistribution& masses, double density,
                                          double gravity) {
  RigidCutLoadModes out;
  for (const double x : cuts_x) {
    for (auto& m : section_cut_modes(x, z_reference)) out.modes.push_back(std::move(m));
  }
  const auto nl = static_cast<Eigen::Index>(out.modes.size());
  std::vector<MassPoint> points;
  for (const auto& e : masses.elements()) points.push_back({e.mass, e.centre_of_gravity});
  const std::vector<rankine::RigidDof> all{rankine::RigidDof::surge, rankine::RigidDof::sway,
                                           rankine::RigidDof::heave, rankine::RigidDof::roll,
                                           rankine::RigidDof::pitch, rankine::RigidDof::yaw};
  const auto rigid = rankine::rigid_body_modes(all);
  out.rows.restoring = generalized_restoring(body_half, out.modes, rigid, points, density, gravity);
  out.rigid_restoring = generalized_restoring(body_half, rigid, points, density, gravity);
  out.rows.inertia = core::MatrixX::Zero(nl, 6);
  for (std::size_t c = 0; c < cuts_x.size(); ++c) {
    const Vec3 p(cuts_x[c], 0.0, z_reference);
    core::MatrixX fore = core::MatrixX::Zero(6, 6);
    for (const auto& e : masses.elements()) {
      if (e.centre_of_gravity.x() > cuts_x[c])
        fore += geometry::rigid_mass_matrix(e.mass, e.centre_of_gravity, e.inertia, p);
    }
    // Rigid dof k (about the origin) as a motion about P: rotations gain the translation θ × P.
    core::MatrixX t = core::MatrixX::Identity(6, 6);
    for (int k = 0; k < 3; ++k) t.block<3, 1>(0, 3 + k) = Vec3::Unit(k).cross(p);
    const auto row = static_cast<Eigen::Index>(2 * c);
    out.rows.inertia.row(row) = fore.row(2) * t;      // shear: heave of the fore part about P
    out.rows.inertia.row(row + 1) = fore.row(4) * t;  // bending: pitch of the fore part about P
  }
  return out;
}

}  // namespace hydroflex::hydroelastic
