/// @file
/// ShipFlow: the parity groups of a mode list stepped together.
#include "hydroflex/rankine/ship_flow.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "hydroflex/core/error.hpp"

namespace hydroflex::rankine {

ShipFlow::ShipFlow(const std::vector<Panel>& body_part, const std::vector<Panel>& free_surface_part,
                   std::vector<BodyMode> modes, const WaveRunOptions& options, bool with_local_flow,
                   std::vector<BodyMode> load_modes)
    : modes_(std::move(modes)), load_modes_(std::move(load_modes)), time_step_(options.time_step) {
  if (modes_.empty()) throw core::InputError("", 0, "dofs", "expected at least one body mode");
  groups_ = group_modes_by_parity(modes_, options.fore_aft_symmetric);
  // Load modes join the group of their parity (a group of load modes alone: a fixed body's flow).
  std::map<std::pair<int, int>, std::size_t> group_of;
  for (std::size_t g = 0; g < groups_.size(); ++g)
    group_of[{static_cast<int>(groups_[g].parity.x_plane), static_cast<int>(groups_[g].parity.y_plane)}] = g;
  load_members_.assign(groups_.size(), {});
  for (std::size_t l = 0; l < load_modes_.size(); ++l) {
    auto parity = load_modes_[l].parity();
    if (!options.fore_aft_symmetric) parity.x_plane = Parity::none;
    const std::pair<int, int> key{static_cast<int>(parity.x_plane), static_cast<int>(parity.y_plane)};
    auto it = group_of.find(key);
    if (it == group_of.end()) {
      groups_.push_back({parity, {}});
      load_members_.emplace_back();
      it = group_of.emplace(key, groups_.size() - 1).first;
    }
    load_members_[it->second].push_back(static_cast<Eigen::Index>(l));
  }
  const Eigen::Index n = num_modes();
  const auto nl = static_cast<Eigen::Index>(load_modes_.size());
  added_mass_infinite_ = local_damping_ = local_restoring_ = MatrixX::Zero(n, n);
  load_added_mass_infinite_ = load_local_damping_ = load_local_restoring_ = MatrixX::Zero(nl, n);
  steady_force_ = VectorX::Zero(n);
  load_steady_force_ = VectorX::Zero(nl);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const auto& group = groups_[g];
    std::vector<BodyMode> members, loads;
    for (const auto k : group.members) members.push_back(modes_[static_cast<std::size_t>(k)]);
    for (const auto l : load_members_[g]) loads.push_back(load_modes_[static_cast<std::size_t>(l)]);
    flows_.push_back(std::make_unique<ParityGroupFlow>(
        body_part, free_surface_part, group.parity, std::move(members), options,
        with_local_flow && !group.members.empty(), std::move(loads)));
    const auto& flow = *flows_.back();
    const std::size_t ng = group.members.size();
    for (std::size_t a = 0; a < ng; ++a)
      steady_force_[group.members[a]] = flow.steady_force()[static_cast<Eigen::Index>(a)];
    for (std::size_t a = 0; a < load_members_[g].size(); ++a)
      load_steady_force_[load_members_[g][a]] = flow.steady_force()[static_cast<Eigen::Index>(ng + a)];
    for (std::size_t b = 0; b < ng; ++b) {
      const auto j = group.members[b];
      const auto c = static_cast<Eigen::Index>(b);
      for (std::size_t a = 0; a < ng; ++a) {
        const auto i = group.members[a];
        const auto r = static_cast<Eigen::Index>(a);
        added_mass_infinite_(i, j) = flow.added_mass_infinite()(r, c);
        local_damping_(i, j) = flow.local_damping()(r, c);
        local_restoring_(i, j) = flow.local_restoring()(r, c);
      }
      for (std::size_t a = 0; a < load_members_[g].size(); ++a) {
        const auto i = load_members_[g][a];
        const auto r = static_cast<Eigen::Index>(ng + a);
        load_added_mass_infinite_(i, j) = flow.added_mass_infinite()(r, c);
        load_local_damping_(i, j) = flow.local_damping()(r, c);
        load_local_restoring_(i, j) = flow.local_restoring()(r, c);
      }
    }
  }
}

ShipFlow::~ShipFlow() = default;

ShipFlow::ShipFlow(const ShipFlow& other)
    : modes_(other.modes_),
      load_modes_(other.load_modes_),
      load_members_(other.load_members_),
      time_step_(other.time_step_),
      groups_(other.groups_),
      added_mass_infinite_(other.added_mass_infinite_),
      local_damping_(other.local_damping_),
      local_restoring_(other.local_restoring_),
      load_added_mass_infinite_(other.load_added_mass_infinite_),
      load_local_damping_(other.load_local_damping_),
      load_local_restoring_(other.load_local_restoring_),
      steady_force_(other.steady_force_),
      load_steady_force_(other.load_steady_force_) {
  flows_.reserve(other.flows_.size());
  for (const auto& flow : other.flows_) flows_.push_back(flow->twin());
}

void ShipFlow::form_normal_derivatives(const std::vector<std::pair<const ShipFlow*, Step*>>& steps) {
  if (steps.empty()) return;
  const std::size_t groups = steps.front().first->flows_.size();
  for (std::size_t g = 0; g < groups; ++g) {
    std::vector<std::pair<const ParityGroupFlow*, ParityGroupFlow::Step*>> of_group;
    for (const auto& [flow, step] : steps) {
      HYDROFLEX_VERIFY(flow->flows_.size() == groups && step->groups.size() == groups,
                       "steps of flows with other parity groups");
      of_group.emplace_back(flow->flows_[g].get(), &step->groups[g]);
    }
    ParityGroupFlow::form_normal_derivatives(of_group);
  }
}

std::unique_ptr<ShipFlow> ShipFlow::twin() const { return std::unique_ptr<ShipFlow>(new ShipFlow(*this)); }

void ShipFlow::start(Eigen::Index frequency) {
  for (auto& flow : flows_) flow->start(frequency);
}

void ShipFlow::start_sea() {
  for (auto& flow : flows_) flow->start_sea();
}

double ShipFlow::time() const { return flows_.front()->time(); }
long long ShipFlow::step_index() const { return flows_.front()->step_index(); }

void ShipFlow::gather(const std::vector<VectorX>& per_group, VectorX& moving, VectorX& loads) const {
  moving = VectorX::Zero(num_modes());
  loads = VectorX::Zero(static_cast<Eigen::Index>(load_modes_.size()));
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const auto& members = groups_[g].members;
    for (std::size_t a = 0; a < members.size(); ++a)
      moving[members[a]] = per_group[g][static_cast<Eigen::Index>(a)];
    const auto ng = static_cast<Eigen::Index>(members.size());
    for (std::size_t a = 0; a < load_members_[g].size(); ++a)
      loads[load_members_[g][a]] = per_group[g][ng + static_cast<Eigen::Index>(a)];
  }
}

VectorX ShipFlow::force() const { return gathered(&ParityGroupFlow::force, false); }
VectorX ShipFlow::load_force() const { return gathered(&ParityGroupFlow::force, true); }
VectorX ShipFlow::froude_krylov_force() const {
  return gathered(&ParityGroupFlow::froude_krylov_force, false);
}
VectorX ShipFlow::load_froude_krylov_force() const {
  return gathered(&ParityGroupFlow::froude_krylov_force, true);
}

VectorX ShipFlow::gathered(VectorX (ParityGroupFlow::*per_group)() const, bool of_loads) const {
  std::vector<VectorX> parts;
  parts.reserve(flows_.size());
  for (const auto& flow : flows_) parts.push_back(((*flow).*per_group)());
  VectorX moving, loads;
  gather(parts, moving, loads);
  return of_loads ? loads : moving;
}

BodyPressure ShipFlow::body_pressure(const VectorX& displacement, const VectorX& velocity,
                                     const VectorX& acceleration) const {
  for (const VectorX* v : {&displacement, &velocity, &acceleration}) {
    HYDROFLEX_VERIFY(v->size() == 0 || v->size() == num_modes(),
                     "body pressure: " << v->size() << " entries for " << num_modes() << " modes");
  }
  BodyPressure pressure = flows_.front()->incident_pressure();
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const auto& members = groups_[g].members;
    const auto of_group = [&](const VectorX& all) {
      VectorX part;
      if (all.size() == 0 || members.empty()) return part;
      part.resize(static_cast<Eigen::Index>(members.size()));
      for (std::size_t a = 0; a < members.size(); ++a) part[static_cast<Eigen::Index>(a)] = all[members[a]];
      return part;
    };
    pressure.disturbance +=
        flows_[g]->disturbance_pressure(of_group(displacement), of_group(velocity), of_group(acceleration));
  }
  return pressure;
}

ShipFlow::Step ShipFlow::compute(const VectorX& velocity, const VectorX& displacement) const {
  HYDROFLEX_VERIFY(velocity.size() == 0 || velocity.size() == num_modes(),
                   "velocity of " << velocity.size() << " modes for " << num_modes());
  HYDROFLEX_VERIFY(displacement.size() == 0 || displacement.size() == num_modes(),
                   "displacement of " << displacement.size() << " modes for " << num_modes());
  Step step;
  std::vector<VectorX> force, froude_krylov;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const auto& members = groups_[g].members;
    const auto ng = static_cast<Eigen::Index>(members.size());
    VectorX v, q;
    if (velocity.size() > 0 && ng > 0) {
      v.resize(ng);
      for (Eigen::Index a = 0; a < ng; ++a) v[a] = velocity[members[static_cast<std::size_t>(a)]];
    }
    if (displacement.size() > 0 && ng > 0) {
      q.resize(ng);
      for (Eigen::Index a = 0; a < ng; ++a) q[a] = displacement[members[static_cast<std::size_t>(a)]];
    }
    step.groups.push_back(flows_[g]->compute(v, q));
    force.push_back(step.groups.back().force);
    froude_krylov.push_back(step.groups.back().froude_krylov_force);
  }
  gather(force, step.force, step.load_force);
  gather(froude_krylov, step.froude_krylov_force, step.load_froude_krylov_force);
  step.time = static_cast<double>(step_index() + 1) * time_step_;
  return step;
}

void ShipFlow::append_state(core::StateWriter& out) const {
  out.put(static_cast<double>(flows_.size()));
  for (const auto& flow : flows_) {
    const FreeSurfaceState& s = flow->free_surface_state();
    out.put(static_cast<double>(s.step));
    out.put(s.elevation);
    out.put(s.potential);
    out.put(s.previous_potential);
  }
}

void ShipFlow::restore_state(core::StateReader& in) {
  if (in.get() != static_cast<double>(flows_.size()))
    throw core::InputError(
        "", 0, "checkpoint",
        "expected the checkpoint of this run's flow (another number of parity groups): run "
        "without --resume to start over");
  for (auto& flow : flows_) {
    FreeSurfaceState s;
    const double step = in.get();
    const Eigen::Index n = flow->free_surface_state().elevation.size();
    s.elevation = in.get_vector(n);
    s.potential = in.get_vector(n);
    s.previous_potential = in.get_vector(n);
    if (!(step >= 0.0) || step != std::floor(step) || step > 1e15)
      throw core::InputError("", 0, "checkpoint", "expected a step index in the flow's checkpoint");
    s.step = static_cast<long long>(step);
    flow->restore_free_surface(std::move(s));
  }
}

void ShipFlow::commit(Step step) {
  HYDROFLEX_VERIFY(step.groups.size() == flows_.size(), "commit of a step of another flow");
  for (std::size_t g = 0; g < flows_.size(); ++g) flows_[g]->commit(std::move(step.groups[g]));
}

double ShipFlow::stable_time_step() const {
  double dt = 1e300;
  for (const auto& flow : flows_) dt = std::min(dt, flow->stable_time_step());
  return dt;
}

long long ShipFlow::unknowns() const {
  long long n = 0;
  for (const auto& flow : flows_) n = std::max(n, flow->unknowns());
  return n;
}

double ShipFlow::setup_seconds() const {
  double s = 0.0;
  for (const auto& flow : flows_) s += flow->setup_seconds();
  return s;
}

std::unique_ptr<ShipFlow> make_ship_flow(const std::vector<Panel>& body_part,
                                         const std::vector<Panel>& free_surface_part,
                                         std::vector<BodyMode> modes, const WaveRunOptions& options,
                                         bool with_local_flow, std::vector<BodyMode> load_modes,
                                         const ShipFlow* set_up) {
  if (set_up == nullptr) {
    return std::make_unique<ShipFlow>(body_part, free_surface_part, std::move(modes), options,
                                      with_local_flow, std::move(load_modes));
  }
  const auto same_names = [](const std::vector<BodyMode>& a, const std::vector<BodyMode>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const BodyMode& x, const BodyMode& y) { return x.name() == y.name(); });
  };
  HYDROFLEX_VERIFY(same_names(set_up->modes(), modes) && same_names(set_up->load_modes(), load_modes),
                   "a twin flow for other modes");
  HYDROFLEX_VERIFY(
      std::abs(options.time_step - set_up->time_step()) <= 1e-12 * options.time_step,
      "a twin flow for the time step " << set_up->time_step() << " s, not " << options.time_step);
  return set_up->twin();
}

}  // namespace hydroflex::rankine
