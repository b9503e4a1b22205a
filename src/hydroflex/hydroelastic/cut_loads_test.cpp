// Sectional loads of the rigid motions (rankine::compute_motions with the hinge modes of
// rigid_section_cut_modes as load modes) against those of the modal ship without elastic modes
// (ModalShip::section_loads): the same force summation on the same flow, mass model and wave.
#include "hydroflex/hydroelastic/cut_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "hydroflex/geometry/wigley_hull.hpp"
#include "hydroflex/hydroelastic/modal_ship.hpp"
#include "hydroflex/rankine/motion_solver.hpp"
#include "hydroflex/rankine/ship_mesh.hpp"

namespace hydroflex::hydroelastic {
namespace {

using core::MatrixX;
using core::VectorX;

// The beam's consistent element mass matrices hold a uniform element's rigid-body inertia exactly
// (mass m_e at its midpoint, m_e L_e²/12 about it; no rotary inertia), so the mass distribution of
// its elements is the same mass model: equal to round-off (bound 1e-9 of the largest load of each kind).
TEST(RigidSectionCutModes, RigidMotionLoadsEqualTheModalShipWithoutElasticModes) {
  const auto hull = geometry::WigleyHull::classic(1.0, 0.1, 0.0625, 0.0625);
  rankine::ShipMeshSettings settings;
  settings.hull.num_stations = 20;
  settings.hull.num_girth = 5;
  settings.free_surface.panels_per_length = 10;
  settings.free_surface.num_side = 8;
  const auto mesh = rankine::ship_mesh(hull.mesh(40, 8, 4), settings);
  constexpr double kRho = 1000.0;
  structure::BeamDefinition d;
  d.x_aft = -0.5;
  d.length = 1.0;
  d.elements = 20;
  structure::SectionProperties p;
  p.bending_stiffness_vertical = 1e3;
  p.mass_per_length = kRho * hull.volume();
  p.neutral_axis_z = p.mass_centre_z = -0.01;
  d.sections = {structure::SectionRow{-0.5, std::numeric_limits<double>::quiet_NaN(), p}};
  const structure::TimoshenkoBeam beam(d);
  const auto dry = structure::compute_dry_modes(beam, 4);
  auto flow = rankine::wave_run_options_from(mesh.options);
  flow.density = kRho;
  flow.amplitude = 0.001;
  flow.heading = core::kPi;
  flow.frequencies = {std::sqrt(2.0 * core::kPi * core::kGravity / 1.25)};
  flow.ramp_periods = 2.0;
  flow.fit_periods = 1.0;
  const std::size_t node = beam.nearest_node(0.1);
  ModalShipOptions options;
  options.elastic_modes = 0;
  options.cuts_x = {beam.node_x()[node]};
  ModalShip ship(mesh.body, mesh.free_surface, flow, beam, dry, options);
  const long long steps = rankine::wave_run_steps(flow, flow.frequencies[0]).steps;
  ship.start(0);
  std::vector<CutLoads> modal{ship.section_loads(ship.state())};
  for (long long n = 0; n < steps; ++n) {
    ship.commit(ship.compute());
    modal.push_back(ship.section_loads(ship.state()).front());
  }

  std::vector<geometry::MassElement> elements;
  for (std::size_t e = 0; e < beam.num_elements(); ++e) {
    const double length = beam.node_x()[e + 1] - beam.node_x()[e], m = p.mass_per_length * length;
    geometry::MassElement element;
    element.mass = m;
    element.centre_of_gravity = Vec3(0.5 * (beam.node_x()[e] + beam.node_x()[e + 1]), 0.0, p.mass_centre_z);
    element.inertia.diagonal() << 0.0, m * length * length / 12.0, m * length * length / 12.0;
    elements.push_back(element);
  }
  const auto cuts = rigid_section_cut_modes(mesh.body, options.cuts_x, beam.node_neutral_axis_z(node),
                                            geometry::MassDistribution(elements), kRho, flow.gravity);
  rankine::MotionOptions motion;
  static_cast<rankine::WaveRunOptions&>(motion) = flow;
  motion.dofs = {rankine::RigidDof::heave, rankine::RigidDof::pitch};
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      motion.body.mass(2 + 2 * a, 2 + 2 * b) = ship.mass()(a, b);
      motion.body.restoring(2 + 2 * a, 2 + 2 * b) = ship.restoring()(a, b);
    }
  }
  motion.load_modes = cuts.modes;
  motion.load_rows = cuts.rows;
  const auto rigid = rankine::compute_motions(mesh.body, mesh.free_surface, motion);
  ASSERT_EQ(rigid.load.size(), 1U);
  ASSERT_EQ(rigid.load[0].cols(), steps + 1);
  double largest = 0.0, largest_shear = 0.0, worst_shear = 0.0, worst_bending = 0.0;
  for (long long n = 0; n <= steps; ++n) {
    const auto& m = modal[static_cast<std::size_t>(n)];
    largest = std::max(largest, std::abs(m.vertical_bending_moment));
    largest_shear = std::max(largest_shear, std::abs(m.vertical_shear_force));
    worst_shear = std::max(worst_shear, std::abs(rigid.load[0](0, n) - m.vertical_shear_force));
    worst_bending = std::max(worst_bending, std::abs(rigid.load[0](1, n) - m.vertical_bending_moment));
  }
  std::printf(
      "rigid vs modal ship sectional loads: max|Q| %.4e N, max|M| %.4e N m, differences %.3e N, "
      "%.3e N m\n",
      largest_shear, largest, worst_shear, worst_bending);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(worst_bending, 1e-9 * largest);
  EXPECT_LT(worst_shear, 1e-9 * largest_shear);
}

}  // namespace
}  // namespace hydroflex::hydroelastic
