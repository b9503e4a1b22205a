// Issue 13 performance: the seed's Table 1 case 17 on the DTC at full scale
// (validation/dtc_table1/case_17.yaml: 18 kn, head seas, 41 GWM sections, 18 sensors, split_whipping,
// 3 cuts) shortened to 80 s of simulated time, run through the case layer as `hydroflex run` runs
// it, set-up included (hull, sections, modes, the ship's flow, which the ship without slamming shares); the
// slamming tables and the flow operators (LU, Dirichlet-to-Neumann matrix, growth probe) come from the
// case's on-disk cache (`cache_directory`), filled by a first run outside the timing. Counters: the
// steps, the wall time per step including the set-up, the bandwidth floor of a step (the shared dense flow
// operator read once for both ships and each ship's wave-pattern responses, rankine::step_stream_bytes) and
// the ratio. The run's own summary line
// ("time loop ... x the floor") splits the set-up from the time loop. Skips without the full-scale
// hull (validation/dtc_table1/make_full_scale_hull.py writes out/dtc_full_scale/).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/core/memory_stream.hpp"
#include "hydroflex/io/case_reader.hpp"
#include "hydroflex/io/results_writer.hpp"
#include "hydroflex/rankine/flow_estimate.hpp"

namespace {

namespace fs = std::filesystem;
using namespace hydroflex;  // NOLINT(google-build-using-namespace): benchmark file

hydroflex::core::RunSummary run_case_17(const fs::path& out) {
  const fs::path dir = fs::path(HYDROFLEX_SOURCE_DIR) / "validation" / "dtc_table1";
  std::ifstream in(dir / "case_17.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string full = "duration: 101}";
  const auto at = text.find(full);
  if (at == std::string::npos) return {};
  text.replace(at, full.size(), "duration: 80}");
  auto doc = io::CaseDocument::parse(text, "case_17.yaml", dir);
  auto run = cases::prepare_case(doc);
  fs::remove_all(out);
  return run->run(cases::RunContext{out, 2, core::Verbosity::quiet, "case_17.yaml"});
}

void BM_Case17FullScale80s(benchmark::State& state) {
  if (!fs::exists(fs::path(HYDROFLEX_SOURCE_DIR) / "out" / "dtc_full_scale" / "DTC-full-scale.stl")) {
    state.SkipWithError("out/dtc_full_scale/DTC-full-scale.stl missing: run make_full_scale_hull.py");
    return;
  }
  const fs::path out = fs::temp_directory_path() / ("hydroflex_case17_" + std::to_string(getpid()));
  (void)run_case_17(out);  // fills the slamming-table and flow-operator cache
  core::RunSummary summary;
  for (auto _ : state) summary = run_case_17(out);
  io::ResultsFile file(out / "results.nc");
  const auto free_surface = static_cast<std::size_t>(file.values("free_surface_panels").at(0));
  // Two ships (split_whipping) sharing one parity group's operator (heave, pitch and vertical
  // bending), one wave.
  const double bytes = rankine::step_stream_bytes(free_surface, 2, 2);
  const double floor = core::best_stream_seconds(static_cast<std::size_t>(bytes / 8.0), 5);
  const double per_step = summary.wall_time_s / static_cast<double>(summary.steps);
  state.counters["steps"] = static_cast<double>(summary.steps);
  state.counters["ms_per_step_with_setup"] = 1e3 * per_step;
  state.counters["floor_ms"] = 1e3 * floor;
  state.counters["over_floor"] = per_step / floor;
  for (const auto& note : summary.notes)
    if (note.find("time loop") != std::string::npos || note.find("flow setup") != std::string::npos)
      std::printf("  %s\n", note.c_str());
  fs::remove_all(out);
}
BENCHMARK(BM_Case17FullScale80s)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
