/// @file
/// `case: radiation` (docs/user/radiation.md): added mass A(ω), radiation damping B(ω) and A∞ of a
/// built-in body by the time-domain Rankine panel method (rankine/radiation_solver.hpp): forced
/// impulsive motion per dof → impulse response → Fourier transform. Writes results.nc with
///   omega(omega) rad/s, ka(omega), added_mass(omega, dof_i, dof_j), radiation_damping(omega, dof_i,
///   dof_j), added_mass_inf(dof_i, dof_j), impulse_response(time, dof_i, dof_j)
/// with the dof names as labels of dof_i and dof_j, and the finished impulse responses as they come
/// (RadiationRecords).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/rankine/hemisphere_radiation.hpp"
#include "hydroflex/rankine/radiation_solver.hpp"

namespace hydroflex::cases {

/// Kring's stable Δt·√(g/h_x) of the undamped emplicit Euler scheme at zero speed (method.md §3.3
/// table, F_h ≤ 1) for the aspect ratio α = h_x/h_y: 1.084, 0.965, 0.766 at α = 0.5, 1, 2,
/// linear in between; 1.084 below α = 0.5 and 1.084/√α above 2 (the table's x ↔ y symmetry).
[[nodiscard]] double kring_stability_coefficient(double aspect_ratio);

/// Estimate of the free-surface stability limit of a hemisphere case, min over the polar rings of
/// c(α)·√(h/g), h the radial panel size, α = radial/azimuthal size (`hydroflex check` prints it).
struct StabilityEstimate {
  double time_step = 0.0;     ///< s
  double panel_size = 0.0;    ///< h of the ring that sets it, m
  double aspect_ratio = 0.0;  ///< α of that ring
  double coefficient = 0.0;   ///< c(α)
};
[[nodiscard]] StabilityEstimate estimate_free_surface_stability(
    const rankine::HemisphereRadiationSettings& settings, double gravity);

/// Name and long_name of the dimensionless frequency variable (ka for the hemisphere, kL for hulls).
struct DimensionlessFrequency {
  std::string name;
  std::string long_name;
};
/// results.nc of a radiation run (built-in body and hull), written as it goes
/// (docs/developer/results-file.md): each finished impulse dof appends a record of the unlimited
/// dimension `impulse` (coordinate: the RigidDof number) holding its column of the impulse
/// response, impulse_response_column(impulse, impulse_step, dof_i) (no CSV copy), flushed at once;
/// `run --resume` hands these columns back to the solver, which skips their marching. After the
/// Fourier transforms: added_mass, radiation_damping(omega, dof_i, dof_j), added_mass_inf and
/// impulse_response(time, dof_i, dof_j); omega and the dimensionless frequency ω² length / g from
/// the start.
class RadiationRecords {
 public:
  /// Defines the variables: `options` with its dofs, frequencies, time step and duration.
  RadiationRecords(io::ResultsWriter& writer, const rankine::RadiationOptions& options,
                   const DimensionlessFrequency& frequency_name, double length, double gravity);
  /// After every variable is defined; sets options.on_impulse_done and, with `resume` (the writer
  /// opened with Options::resume), loads the columns of an interrupted run of the same case into
  /// options.finished_impulses, except `recompute`'s (a dof whose marching must run again, for its
  /// free-surface snapshots). A changed case is refused with the keys that differ. Returns the
  /// impulse dofs loaded.
  std::size_t connect(bool resume, rankine::RadiationOptions& options,
                      std::optional<rankine::RigidDof> recompute = std::nullopt);
  /// A, B, a0 and impulse_response of the finished run.
  void write_final(const rankine::RadiationResult& result);

 private:
  void record(rankine::RigidDof dof, const core::MatrixX& column);
  io::ResultsWriter& writer_;
  std::size_t num_dofs_;
  std::size_t num_samples_;
  io::ResultsWriter::VariableId column_id_;
  io::ResultsWriter::VariableId impulse_response_id_;
  std::vector<rankine::RigidDof> recorded_;  // impulses already in results.nc (resumed)
};

/// The matrices' entries, each row by row, one matrix after the other: the layout of a results
/// variable over (…, dof_i, dof_j).
[[nodiscard]] std::vector<double> row_major(const std::vector<core::MatrixX>& matrices);

/// Rethrows an input error of the solver with the case file and the `time.` section on its keys.
[[noreturn]] void throw_on_case_keys(const core::InputError& error, const std::string& case_file);

/// The kind's prepare function (case_kinds.cpp table); a case with `hull:` goes to
/// prepare_hull_radiation (radiation_hull.hpp).
std::unique_ptr<PreparedRun> prepare_radiation(io::CaseDocument& doc, io::CaseNode root);
/// `case: radiation` with a `hull:` block.
std::unique_ptr<PreparedRun> prepare_hull_radiation(io::CaseDocument& doc, io::CaseNode root);

}  // namespace hydroflex::cases
