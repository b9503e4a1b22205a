/// @file
/// Generalised loads on load-only modes by force summation.
#include "hydroflex/rankine/load_modes.hpp"

#include "hydroflex/core/error.hpp"
#include "hydroflex/rankine/ship_flow.hpp"

namespace hydroflex::rankine {

core::VectorX load_mode_forces(const ShipFlow& flow, const LoadModeRows& rows,
                               const core::VectorX& load_force, const core::VectorX& q,
                               const core::VectorX& velocity, const core::VectorX& acceleration) {
  const auto nl = static_cast<Eigen::Index>(flow.load_modes().size());
  const Eigen::Index n = flow.num_modes();
  HYDROFLEX_VERIFY(rows.restoring.rows() == nl && rows.restoring.cols() == n && rows.inertia.rows() == nl &&
                       rows.inertia.cols() == n,
                   "load-mode rows of " << rows.restoring.rows() << " x " << rows.restoring.cols() << " for "
                                        << nl << " load modes x " << n << " modes");
  return load_force - flow.load_added_mass_infinite() * acceleration - flow.load_local_damping() * velocity -
         flow.load_local_restoring() * q - rows.restoring * q - rows.inertia * acceleration;
}

}  // namespace hydroflex::rankine
