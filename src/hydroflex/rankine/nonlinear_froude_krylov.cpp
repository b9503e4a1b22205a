/// @file
/// Weakly nonlinear Froude–Krylov and restoring integral over the instantaneous wetted hull.
#include "hydroflex/rankine/nonlinear_froude_krylov.hpp"

#include <algorithm>
#include <cmath>

#include "hydroflex/core/error.hpp"

namespace hydroflex::rankine {

using core::Vec3;

namespace {
constexpr std::ptrdiff_t kParallelPanels = 4096;  ///< wetted panels from which the loop is parallel
}  // namespace

NonlinearFroudeKrylov::NonlinearFroudeKrylov(const geometry::HullMesh& hull,
                                             const NonlinearFroudeKrylovOptions& options)
    : hull_(hull.full()), options_(options) {
  std::vector<core::InputProblem> problems;
  if (!(options_.density > 0.0) || !std::isfinite(options_.density))
    problems.push_back({"", 0, 0, "density", "expected a positive density (kg/m³)"});
  if (!(options_.gravity > 0.0) || !std::isfinite(options_.gravity))
    problems.push_back({"", 0, 0, "gravity", "expected a positive gravity (m/s²)"});
  if (hull_.num_panels() == 0)
    problems.push_back({"", 0, 0, "hull", "expected a hull mesh, found no panels"});
  if (!problems.empty()) throw core::InputError(std::move(problems));
  NonlinearFroudeKrylovLoads rest;
  integrate({}, 0.0, nullptr, false, rest);
  still_water_ = rest.generalised_force;
}

void NonlinearFroudeKrylov::compute(const std::array<double, 6>& motions, double time,
                                    const waves::IncidentWave* wave,
                                    NonlinearFroudeKrylovLoads& loads) const {
  integrate(motions, time, wave, options_.subtract_still_water, loads);
}

NonlinearFroudeKrylovLoads NonlinearFroudeKrylov::compute(const std::array<double, 6>& motions, double time,
                                                          const waves::IncidentWave* wave) const {
  NonlinearFroudeKrylovLoads loads;
  compute(motions, time, wave, loads);
  return loads;
}

void NonlinearFroudeKrylov::compute(const std::array<double, 6>& motions, const HullDeformation& deformation,
                                    const std::vector<BodyMode>& modes, double time,
                                    const waves::IncidentWave* wave,
                                    NonlinearFroudeKrylovLoads& loads) const {
  const geometry::RigidTransform pose = geometry::RigidTransform::from_motions(motions);
  const waves::IncidentWave* incident = options_.froude_krylov ? wave : nullptr;
  // The moved mesh in the ship frame (flat panels between the moved vertices), clipped there.
  const geometry::HullMesh moved = hull_.deformed([&](const Vec3& vertex) {
    const Vec3 elastic = deformation ? Vec3(vertex + deformation(vertex)) : vertex;
    return Vec3(pose.apply(elastic) - vertex);
  });
  const geometry::WettedSurface& wet = builder_.clip_by_signed_height(moved, [&](const Vec3& vertex) {
    return incident != nullptr ? vertex.z() - incident->elevation(vertex.x(), vertex.y(), time) : vertex.z();
  });
  integrate_wetted(wet, geometry::RigidTransform{}, time, incident, &modes, options_.subtract_still_water,
                   loads);
}

void NonlinearFroudeKrylov::integrate(const std::array<double, 6>& motions, double time,
                                      const waves::IncidentWave* wave, bool subtract,
                                      NonlinearFroudeKrylovLoads& loads) const {
  const geometry::RigidTransform pose = geometry::RigidTransform::from_motions(motions);
  const waves::IncidentWave* incident = options_.froude_krylov ? wave : nullptr;
  // Clip in the body frame by the posed vertex's height above the incident-wave surface.
  const geometry::WettedSurface& wet = builder_.clip_by_signed_height(hull_, [&](const Vec3& vertex) {
    const Vec3 posed = pose.apply(vertex);
    return incident != nullptr ? posed.z() - incident->elevation(posed.x(), posed.y(), time) : posed.z();
  });
  integrate_wetted(wet, pose, time, incident, nullptr, subtract, loads);
}

void NonlinearFroudeKrylov::integrate_wetted(const geometry::WettedSurface& wet,
                                             const geometry::RigidTransform& pose, double time,
                                             const waves::IncidentWave* incident,
                                             const std::vector<BodyMode>* modes, bool subtract,
                                             NonlinearFroudeKrylovLoads& loads) const {
  const double rho = options_.density;
  const double rho_g = rho * options_.gravity;
  const bool restoring = options_.restoring;
  const bool wheeler = options_.stretching == CrestStretching::wheeler;
  const auto pressure = [&](const Vec3& point) {
    double p = restoring ? -rho_g * point.z() : 0.0;
    if (incident != nullptr) {
      if (wheeler) {
        const double elevation = incident->elevation(point.x(), point.y(), time);
        p += incident->dynamic_pressure(Vec3(point.x(), point.y(), point.z() - elevation), time, rho);
      } else {
        p += incident->dynamic_pressure(Vec3(point.x(), point.y(), std::min(point.z(), 0.0)), time, rho);
      }
    }
    return p;
  };
  // Panels in parallel (the wave's and the modes' const calls must be thread-safe), then a serial
  // sum, so that the result does not depend on the number of threads.
  const std::vector<geometry::WettedPanel>& wet_panels = wet.panels();
  const std::vector<geometry::QuadraturePoint>& points = wet.points();
  loads.panels.resize(wet_panels.size());
  const std::size_t nm = modes != nullptr ? modes->size() : 0;
  panel_modal_.assign(wet_panels.size() * nm, 0.0);
  const auto count = static_cast<std::ptrdiff_t>(wet_panels.size());
  // A small hull stays serial: its loop gains little from a second thread and loses much when that
  // thread finds no free core (docs/performance.md, nonlinear loads on the deformed hull).
#pragma omp parallel for schedule(static) if (count >= kParallelPanels)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const geometry::WettedPanel& panel = wet_panels[static_cast<std::size_t>(i)];
    const Vec3 centroid = pose.apply(panel.centroid);
    Vec3 panel_force = Vec3::Zero();
    Vec3 panel_moment = Vec3::Zero();  // about the centroid
    double* modal = nm > 0 ? &panel_modal_[static_cast<std::size_t>(i) * nm] : nullptr;
    for (std::size_t q = panel.first_point; q < panel.first_point + panel.num_points; ++q) {
      const Vec3 position = pose.apply(points[q].position);
      const Vec3 f = (pressure(position) * points[q].weight) * (pose.rotation * points[q].normal);
      panel_force += f;
      panel_moment += (position - centroid).cross(f);
      for (std::size_t j = 0; j < nm; ++j) modal[j] += (*modes)[j].displacement(position).dot(f);
    }
    loads.panels[static_cast<std::size_t>(i)] = {panel.source_panel, centroid, panel_force, panel_moment};
  }
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  double area = 0.0;
  loads.modal_force = core::VectorX::Zero(static_cast<Eigen::Index>(nm));
  for (std::size_t i = 0; i < wet_panels.size(); ++i) {
    const PanelPressureLoad& p = loads.panels[i];
    force += p.force;
    moment += p.moment + (p.centroid - options_.moment_reference).cross(p.force);
    area += wet_panels[i].area;
    for (std::size_t j = 0; j < nm; ++j)
      loads.modal_force[static_cast<Eigen::Index>(j)] += panel_modal_[i * nm + j];
  }
  loads.wetted_area = area;
  for (int i = 0; i < 3; ++i) {
    loads.generalised_force[static_cast<std::size_t>(i)] = force(i);
    loads.generalised_force[static_cast<std::size_t>(i) + 3] = moment(i);
  }
  if (subtract)
    for (std::size_t i = 0; i < 6; ++i) loads.generalised_force[i] -= still_water_[i];
}

}  // namespace hydroflex::rankine
