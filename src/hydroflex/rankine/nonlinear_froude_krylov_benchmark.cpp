// Benchmark of one weakly nonlinear Froude–Krylov + restoring evaluation (issue 10 performance:
// one time step with it < 20 ms on 2 cores; this part should take a few ms): the DTC hull up to
// its deck, posed (heave and pitch), clipped by a steep head-sea wave at Fn 0.15 and integrated,
// with the per-panel loads that the sectional loads use. docs/performance.md, section rankine.
//
// Run: build/.../nonlinear_froude_krylov_benchmark
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "hydroflex/geometry/hydrostatics.hpp"
#include "hydroflex/geometry/mesh_readers.hpp"
#include "hydroflex/geometry/wigley_hull.hpp"
#include "hydroflex/rankine/nonlinear_froude_krylov.hpp"
#include "hydroflex/waves/airy_wave.hpp"

namespace hydroflex::rankine {
namespace {

void run(benchmark::State& state, const geometry::HullMesh& hull, double length) {
  NonlinearFroudeKrylovOptions o;
  o.density = 1000.0;
  o.subtract_still_water = true;
  const NonlinearFroudeKrylov model(hull, o);
  waves::AiryWaveOptions w;
  w.frequency = std::sqrt(core::kGravity * 2.0 * core::kPi / length);  // λ = L
  w.amplitude = 0.03 * length;                                         // H/λ = 0.06
  w.forward_speed = 0.15 * std::sqrt(core::kGravity * length);         // Fn 0.15
  const waves::AiryWave wave(w);
  NonlinearFroudeKrylovLoads loads;
  double t = 0.0;
  for (auto _ : state) {
    const std::array<double, 6> motions{0.0, 0.0, 0.01 * length * std::sin(t), 0.0, 0.02 * std::cos(t), 0.0};
    model.compute(motions, t, &wave, loads);
    benchmark::DoNotOptimize(loads.generalised_force);
    t += 0.01;
  }
  state.counters["panels"] = static_cast<double>(model.hull().num_panels());
  state.counters["wetted"] = static_cast<double>(loads.panels.size());
}

void BM_NonlinearFroudeKrylovDtc(benchmark::State& state) {
  const std::filesystem::path file =
      "/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("missing DTC-scaled.stl.gz (openfoam-examples)");
    return;
  }
  geometry::Placement p;
  p.draft = 0.244;
  const geometry::HullMesh dtc = geometry::read_stl(file);
  const geometry::HullMesh placed = dtc.transformed(p.transform());
  const double length = placed.bounding_box().extent().x();
  run(state,
      placed.translated(core::Vec3(-geometry::compute_hydrostatics(placed).centre_of_buoyancy.x(), 0.0, 0.0)),
      length);
}
BENCHMARK(BM_NonlinearFroudeKrylovDtc)->Unit(benchmark::kMillisecond);

void BM_NonlinearFroudeKrylovWigley5000(benchmark::State& state) {
  // Journée Wigley I up to a 0.1 m freeboard, both sides: 5 000 panels (the Rankine body mesh size).
  run(state, geometry::WigleyHull::journee(1, 0.1).mesh(100, 20, 5), 3.0);
}
BENCHMARK(BM_NonlinearFroudeKrylovWigley5000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hydroflex::rankine
