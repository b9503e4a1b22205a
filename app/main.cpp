// hydroflex command-line interface: a thin layer over the library (cases/ does the work).
//
//   hydroflex run CASE.yaml [-o DIR] [--threads N] [-q|-v] [--plot] [--resume]
//   hydroflex check CASE.yaml
//   hydroflex plot RESULTS.nc [-o DIR] [--nondimensional]
//   [mpirun -n N] hydroflex sweep SWEEP.yaml [-o DIR] [--threads N] [-q|-v] [--force]
//   hydroflex --version
//
// Exit codes: 0 success, 2 input error, 3 numerical failure, 1 internal error.
#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "hydroflex/cases/case_kind.hpp"
#include "hydroflex/cases/mesh_export.hpp"
#include "hydroflex/cases/run_case.hpp"
#include "hydroflex/core/error.hpp"
#include "hydroflex/core/log.hpp"
#include "hydroflex/core/version.hpp"
#include "hydroflex/io/case_reader.hpp"
#include "hydroflex/sweep/parallel_session.hpp"
#include "hydroflex/sweep/sweep_plan.hpp"
#include "hydroflex/sweep/sweep_runner.hpp"

namespace {

constexpr int kExitSuccess = 0;
constexpr int kExitInternal = 1;
constexpr int kExitInput = 2;
constexpr int kExitNumerical = 3;

namespace fs = std::filesystem;
using hydroflex::core::Verbosity;

void print_input_error(const hydroflex::core::InputError& error) {
  const auto& problems = error.problems();
  std::fprintf(stderr, "hydroflex: %zu input problem(s):\n", problems.size());
  for (const auto& p : problems) std::fprintf(stderr, "  %s\n", p.to_string().c_str());
}

/// Run the Python plotter (Debian's /usr/bin/python3 with matplotlib) on a results file.
int run_plotter(const fs::path& results, const fs::path& out_dir, bool nondimensional = false) {
  const char* python_dir_env = std::getenv("HYDROFLEX_PYTHON_DIR");
  const std::string python_dir = python_dir_env != nullptr ? python_dir_env : HYDROFLEX_PYTHON_DIR;
  const char* python_env = std::getenv("HYDROFLEX_PYTHON");
  const std::string python = python_env != nullptr ? python_env : HYDROFLEX_PYTHON;
  const pid_t child = fork();
  if (child < 0) throw hydroflex::core::InternalError("cannot start the plotter (fork failed)");
  if (child == 0) {
    const char* old_path = std::getenv("PYTHONPATH");
    const std::string path = old_path != nullptr ? python_dir + ":" + old_path : python_dir;
    setenv("PYTHONPATH", path.c_str(), 1);
    setenv("MPLBACKEND", "Agg", 1);
    const std::string results_text = results.string();
    const std::string out_text = out_dir.string();
    std::vector<const char*> argv{python.c_str(),       "-m", "hydroflex_post.plot",
                                  results_text.c_str(), "-o", out_text.c_str()};
    if (nondimensional) argv.push_back("--nondimensional");
    argv.push_back(nullptr);
    execv(python.c_str(), const_cast<char* const*>(argv.data()));  // NOLINT: execv's C signature
    std::fprintf(stderr, "hydroflex: cannot execute %s (install python3-matplotlib: scripts/install-deps)\n",
                 python.c_str());
    _exit(kExitInternal);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (!WIFEXITED(status)) return kExitInternal;
  return WEXITSTATUS(status);
}

}  // namespace

// Every exception of the library is caught below; CLI11's own are handled by CLI11_PARSE.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  CLI::App app{"hydroflex: slamming loads and hydroelastic whipping/springing of ships in waves"};
  app.set_version_flag("--version", fmt::format("hydroflex {} (git {})", hydroflex::core::version(),
                                                hydroflex::core::git_hash()));
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 2 input error, 3 numerical failure, 1 internal error.");

  std::string fault_injection;  // hidden: lets tests exercise the internal-error exit code
  app.add_option("--fault-injection", fault_injection)->group("");

  // run
  auto* run =
      app.add_subcommand("run", "Run a case file and write results.nc (+ CSV) to the output directory");
  std::string run_case;
  std::string run_out;
  int threads = 0;
  bool quiet = false;
  bool verbose = false;
  bool plot_after = false;
  bool resume = false;
  run->add_option("case", run_case, "Case file (YAML)")->required();
  run->add_option("-o,--output", run_out, "Output directory (default: out/<case file name>)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::Range(0, 4096));
  run->add_flag("-q,--quiet", quiet, "Only warnings and errors");
  run->add_flag("-v,--verbose", verbose, "Debug output");
  run->add_flag("--plot", plot_after, "Draw PNG plots of the results afterwards");
  run->add_flag("--resume", resume,
                "Continue an interrupted run from its results.nc (same case, same output directory)");
  bool force = false;
  run->add_flag("--force", force, "Run even when the memory estimate exceeds this machine's memory");

  // check
  auto* check = app.add_subcommand(
      "check", "Validate a case file: print it resolved (defaults filled) or every problem");
  std::string check_case;
  check->add_option("case", check_case, "Case file (YAML)")->required();
  bool check_force = false;
  check->add_flag("--force", check_force,
                  "Call the case valid even when its memory estimate exceeds this machine's");

  // plot
  auto* plot = app.add_subcommand("plot", "Draw PNG plots of a results.nc (docs/user/plots.md)");
  std::string plot_results;
  std::string plot_out;
  plot->add_option("results", plot_results, "results.nc")->required();
  plot->add_option("-o,--output", plot_out, "Directory for the PNG files (default: beside results.nc)");
  bool plot_nondimensional = false;
  plot->add_flag("--nondimensional", plot_nondimensional,
                 "Seakeeping coefficients divided by rho, displaced volume, L and g (docs/user/plots.md)");

  // mesh (cases/mesh_export.hpp): every mesh of a case as .vtu, plus the hydrostatics report
  auto* mesh =
      app.add_subcommand("mesh", "Write the meshes of a case (hull, wetted surface, free surface, sections)");
  std::string mesh_case;
  std::string mesh_out = "meshes";
  mesh->add_option("case", mesh_case, "Case file (YAML) with hull: and condition: blocks")->required();
  mesh->add_option("-o,--output", mesh_out, "Output directory (default: meshes)");

  // sweep (sweep/sweep_runner.hpp): a base case over lists of parameters, on MPI ranks under mpirun
  auto* sweep = app.add_subcommand(
      "sweep",
      "Run a base case over lists of parameters (docs/user/sweep.md); under mpirun, one case per rank");
  std::string sweep_file;
  std::string sweep_out;
  int sweep_threads = 0;
  bool sweep_quiet = false;
  bool sweep_verbose = false;
  bool sweep_force = false;
  sweep->add_option("sweep", sweep_file, "Sweep file (YAML)")->required();
  sweep->add_option("-o,--output", sweep_out, "Output directory (default: out/<sweep file name>)");
  sweep
      ->add_option("--threads", sweep_threads,
                   "OpenMP threads per rank (default: the node's cores / its ranks)")
      ->check(CLI::Range(0, 4096));
  sweep->add_flag("-q,--quiet", sweep_quiet, "Only warnings and errors");
  sweep->add_flag("-v,--verbose", sweep_verbose, "Debug output");
  sweep->add_flag("--force", sweep_force,
                  "Run cases even when their memory estimate exceeds this machine's memory");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad command line (`--threads -3`, an unknown option) is an
    // input error: CLI11 prints what it expected and found, the exit code is 2.
    const int cli_status = app.exit(e);
    return cli_status == 0 ? kExitSuccess : kExitInput;
  }

  // Under mpirun the ranks other than 0 leave the messages to rank 0 (they would repeat them).
  bool report_errors = true;
  try {
    if (fault_injection == "internal") throw std::logic_error("fault injected for testing");
    if (fault_injection == "numerical") throw hydroflex::core::NumericalError("fault injected for testing");

    if (*check) {
      hydroflex::core::configure_logging(Verbosity::normal);
      auto doc = hydroflex::io::CaseDocument::load(check_case);
      auto prepared = hydroflex::cases::prepare_case(doc);
      prepared->check_inputs();  // hull files and the checks that need them, as `run` reads them
      std::fputs(doc.resolved_text().c_str(), stdout);
      // The kind's report (stability estimates, warnings) on stderr, before the verdict line.
      for (const auto& line : prepared->check_report()) std::fprintf(stderr, "hydroflex: %s\n", line.c_str());
      // The memory and wall-time estimate; a run that cannot fit is an input error unless forced.
      if (const auto estimate = prepared->estimate()) {
        std::fprintf(stderr, "hydroflex: %s\n", hydroflex::core::describe(*estimate).c_str());
        hydroflex::core::check_fits_machine(*estimate, check_force, check_case);
      }
      std::fprintf(stderr, "hydroflex: %s is valid\n", check_case.c_str());
      return kExitSuccess;
    }

    if (*mesh) {
      hydroflex::core::configure_logging(Verbosity::normal);
      auto doc = hydroflex::io::CaseDocument::load(mesh_case);
      const auto summary = hydroflex::cases::export_meshes(doc, mesh_out);
      std::fprintf(stderr, "%s\n", summary.brief_report().c_str());
      return kExitSuccess;
    }

    if (*plot) {
      hydroflex::core::configure_logging(Verbosity::normal);
      const fs::path results(plot_results);
      if (!fs::exists(results)) {
        throw hydroflex::core::InputError(plot_results, 0, "", "results file not found");
      }
      const fs::path out = plot_out.empty() ? results.parent_path() : fs::path(plot_out);
      return run_plotter(results, out.empty() ? fs::path(".") : out, plot_nondimensional);
    }

    if (*sweep) {
      hydroflex::sweep::ParallelSession session(argc, argv);
      report_errors = session.rank() == 0;
      const Verbosity verbosity =
          sweep_quiet ? Verbosity::quiet : (sweep_verbose ? Verbosity::verbose : Verbosity::normal);
      hydroflex::core::configure_logging(verbosity);
      if (session.size() > 1)
        spdlog::default_logger()->set_pattern(fmt::format("[%^%l%$] [rank {}] %v", session.rank()));
      const fs::path out_dir =
          sweep_out.empty() ? fs::path("out") / fs::path(sweep_file).stem() : fs::path(sweep_out);
      const auto plan =
          hydroflex::sweep::load_sweep(sweep_file, {hydroflex::sweep::sweep_cache_directory(out_dir),
                                                    hydroflex::sweep::sweep_flow_cache_directory(out_dir)});
      const auto outcome =
          hydroflex::sweep::run_sweep(plan, {out_dir, sweep_threads, verbosity, sweep_force}, session);
      if (session.rank() == 0) {
        std::fprintf(stderr, "%s\n", outcome.brief_report().c_str());
        std::fprintf(stderr, "hydroflex: summary in %s\n", (out_dir / "sweep_summary.csv").string().c_str());
      }
      return kExitSuccess;
    }

    // run
    const Verbosity verbosity = quiet ? Verbosity::quiet : (verbose ? Verbosity::verbose : Verbosity::normal);
    hydroflex::core::configure_logging(verbosity);
    if (threads > 0) omp_set_num_threads(threads);
    auto doc = hydroflex::io::CaseDocument::load(run_case);
    const fs::path out_dir =
        run_out.empty() ? fs::path("out") / fs::path(run_case).stem() : fs::path(run_out);
    const auto summary =
        hydroflex::cases::run_case(doc, run_case, {out_dir, threads, verbosity, resume, force});
    std::fprintf(stderr, "%s\n", summary.brief_report().c_str());
    std::fprintf(stderr, "hydroflex: results in %s\n", (out_dir / "results.nc").string().c_str());
    if (plot_after) {
      const int rc = run_plotter(out_dir / "results.nc", out_dir);
      if (rc != 0) return rc;
      std::fprintf(stderr, "hydroflex: plots in %s\n", out_dir.string().c_str());
    }
    return kExitSuccess;
  } catch (const hydroflex::core::InputError& e) {
    if (report_errors) print_input_error(e);
    return kExitInput;
  } catch (const hydroflex::core::NumericalError& e) {
    std::fprintf(stderr, "hydroflex: numerical failure: %s\n", e.what());
    return kExitNumerical;
  } catch (const fs::filesystem_error& e) {
    // A path the user gave that cannot be created or written: named as what it is.
    std::fprintf(stderr, "hydroflex: %s\n", hydroflex::cases::describe_filesystem_error(e).c_str());
    return kExitInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "hydroflex: out of memory: this case needs more memory than the machine gives it (reduce "
                 "the panel count, the free-surface size or the number of stored steps)\n");
    return kExitInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydroflex: internal error (please report it): %s\n", e.what());
    return kExitInternal;
  }
}
