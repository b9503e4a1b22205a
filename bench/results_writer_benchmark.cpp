// Cost of recording results (docs/performance.md, docs/developer/results-file.md): the record of
// one coupled ship step, a 10 000-step run of that record with its flushes, and one flush after
// N records are already in the file (it must not grow with N: the writer appends, never rewrites).
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

#include "hydroflex/core/state_buffer.hpp"
#include "hydroflex/io/results_writer.hpp"

namespace {

using hydroflex::io::ResultsWriter;

std::filesystem::path bench_dir() {
  return std::filesystem::temp_directory_path() / ("hydroflex_bench_" + std::to_string(getpid()));
}

// The coupled ship run's record: 3 series over 41 sections (slamming force, vertical shear,
// vertical bending moment), 20 sensor pressures, 20 scalars (motions, energies, event states).
struct ShipRecord {
  std::vector<ResultsWriter::VariableId> scalars;
  std::vector<ResultsWriter::VariableId> per_section;
  ResultsWriter::VariableId sensors = 0;
  std::vector<double> section_values = std::vector<double>(41, 1.0);
  std::vector<double> sensor_values = std::vector<double>(20, 2.0);

  explicit ShipRecord(ResultsWriter& writer) {
    writer.add_dimension("section", 41);
    writer.add_dimension("sensor", 20);
    for (int i = 0; i < 20; ++i)
      scalars.push_back(writer.add_time_series({fmt::format("s{}", i), {"time"}, "1", "x"}));
    for (const char* name : {"slamming_force", "vertical_shear", "vertical_bending_moment"})
      per_section.push_back(writer.add_time_series({name, {"time", "section"}, "N", "x"}));
    sensors = writer.add_time_series({"sensor_pressure", {"time", "sensor"}, "Pa", "x"});
  }
  void record(ResultsWriter& writer, double t, std::vector<double>* checkpoint = nullptr) const {
    writer.begin_step(t);
    for (auto id : scalars) writer.set(id, t);
    for (auto id : per_section) writer.set(id, section_values);
    writer.set(sensors, sensor_values);
    if (checkpoint != nullptr) writer.set_checkpoint(std::move(*checkpoint));
    writer.end_step();
  }
};

// One step of the record, no flush; range(0) = 1: with the CSV copies, 0: results.nc only.
void BM_RecordOneStep(benchmark::State& state) {
  std::filesystem::remove_all(bench_dir());
  ResultsWriter writer(bench_dir(), {.case_kind = "bench"},
                       {.flush_interval_s = 1e9, .write_csv = state.range(0) != 0});
  const ShipRecord record(writer);
  double t = 0.0;
  for (auto _ : state) {
    record.record(writer, t);
    t += 1e-3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RecordOneStep)->Arg(1)->Arg(0);

// A whole 10 000-step run of the record with a flush every `range(0)` steps (100: 100 flushes, far
// more than the 2 s interval gives a run whose steps take ≥ 0.1 ms), CSV included, finish() and
// its check of the final file included. Reported per step.
void BM_Run10000Steps(benchmark::State& state) {
  const auto every = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::filesystem::remove_all(bench_dir());
    ResultsWriter writer(bench_dir(), {.case_kind = "bench"}, {.flush_interval_s = 1e9, .write_csv = true});
    const ShipRecord record(writer);
    for (int n = 0; n < 10000; ++n) {
      record.record(writer, 1e-3 * n);
      if ((n + 1) % every == 0) writer.flush();
    }
    writer.finish({});
  }
  // Items = steps: the "per item" time printed by the benchmark is the cost of one step.
  state.SetItemsProcessed(state.iterations() * 10000);
}
BENCHMARK(BM_Run10000Steps)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// One flush of 100 new steps after `range(0)` steps are already in results.nc: constant in
// range(0) (the old writer's rewrite grew linearly: 8.6 ms at 1 000, 2.07 s at 100 000 steps).
void BM_FlushAfter(benchmark::State& state) {
  std::filesystem::remove_all(bench_dir());
  ResultsWriter writer(bench_dir(), {.case_kind = "bench"}, {.flush_interval_s = 1e9, .write_csv = false});
  const ShipRecord record(writer);
  double t = 0.0;
  for (int64_t i = 0; i < state.range(0); ++i) {
    record.record(writer, t);
    t += 1e-3;
    if ((i + 1) % 10000 == 0) writer.flush();
  }
  writer.flush();
  for (auto _ : state) {
    state.PauseTiming();
    for (int i = 0; i < 100; ++i) {
      record.record(writer, t);
      t += 1e-3;
    }
    state.ResumeTiming();
    writer.flush();
  }
}
BENCHMARK(BM_FlushAfter)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

// The checkpoint of a coupled DTC run (issue 11: < 1 s): two ships (split_whipping), each a
// ShipFlow of one parity group with 4 000 free-surface panels (step, ζ, ψ^{n+½}, ψ^{n−½}) and a
// modal state of 10 modes (t, q, q̇, q̈, 4 cut modes' forces), 41 GWM sections' event states (4
// numbers each): built with core::StateWriter as the run builds it, set, and flushed with 100 new
// steps. range(0) = 0: the same flush without a checkpoint (the difference is the checkpoint's cost).
void BM_CheckpointOfACoupledDtcRun(benchmark::State& state) {
  std::filesystem::remove_all(bench_dir());
  ResultsWriter writer(bench_dir(), {.case_kind = "bench"}, {.flush_interval_s = 1e9, .write_csv = false});
  const ShipRecord record(writer);
  const hydroflex::core::VectorX surface = hydroflex::core::VectorX::Constant(4000, 0.1);
  const hydroflex::core::VectorX modal = hydroflex::core::VectorX::Constant(10, 0.2);
  const hydroflex::core::VectorX cuts = hydroflex::core::VectorX::Constant(4, 0.3);
  double t = 0.0;
  std::size_t doubles = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (int i = 0; i < 99; ++i) {
      record.record(writer, t);
      t += 1e-3;
    }
    state.ResumeTiming();
    std::vector<double> checkpoint;
    if (state.range(0) != 0) {
      hydroflex::core::StateWriter out;
      for (int ship = 0; ship < 2; ++ship) {
        out.put(t);
        for (int k = 0; k < 3; ++k) out.put(modal);
        out.put(cuts);
        out.put(1.0);  // parity groups
        out.put(1000.0);
        for (int k = 0; k < 3; ++k) out.put(surface);
      }
      for (int s = 0; s < 41 * 4; ++s) out.put(0.5);
      doubles = out.data().size();
      checkpoint = out.release();
    }
    record.record(writer, t, state.range(0) != 0 ? &checkpoint : nullptr);
    t += 1e-3;
    writer.flush();
  }
  state.counters["checkpoint_doubles"] = static_cast<double>(doubles);
}
BENCHMARK(BM_CheckpointOfACoupledDtcRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
