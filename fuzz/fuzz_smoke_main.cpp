// The fuzz targets without libFuzzer (ctest `fuzz_smoke_<target>`, in every test build, so the
// ASan/UBSan suite of `make test` runs them): each seed file once, then mutations of the seeds for a
// few seconds from a fixed PRNG seed (bit flips, byte and digit replacements, insertions, deletions,
// duplicated and spliced chunks, truncation). A short fuzz run with a repeatable sequence of inputs
// (the count depends on the machine's speed); `make fuzz` is the long coverage-guided one.
//
//   fuzz_smoke_<target> [--seconds S] SEED_FILE_OR_DIR...
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Bytes = std::vector<std::uint8_t>;

/// Seeds of the extensions the make-fuzz script takes, below 64 KiB.
void collect(const std::filesystem::path& path, std::vector<Bytes>& seeds) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(path))
      if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // the same order on every machine
    for (const auto& f : files) {
      const std::string name = f.filename().string();
      for (const char* ext : {".yaml", ".csv", ".stl", ".stl.gz", ".gdf", ".hst", ".vtk", ".frd"}) {
        const std::string e = ext;
        if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0 &&
            fs::file_size(f) < 65536) {
          collect(f, seeds);
          break;
        }
      }
    }
    return;
  }
  std::ifstream in(path, std::ios::binary);
  seeds.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

Bytes mutate(const std::vector<Bytes>& seeds, std::mt19937_64& rng) {
  const auto pick = [&](std::size_t n) { return n == 0 ? std::size_t{0} : std::size_t(rng() % n); };
  Bytes b = seeds[pick(seeds.size())];
  const int edits = 1 + static_cast<int>(pick(8));
  static const char kInteresting[] = "-0123456789.eE+\n\r\t ,:[]{}\"'#&*!|>%@`\xff";
  for (int k = 0; k < edits; ++k) {
    const std::size_t at = pick(b.size() + 1);
    switch (pick(8)) {
      case 0:
        if (!b.empty()) b[pick(b.size())] ^= static_cast<std::uint8_t>(1U << pick(8));
        break;
      case 1:
        if (!b.empty())
          b[pick(b.size())] = static_cast<std::uint8_t>(kInteresting[pick(sizeof kInteresting - 1)]);
        break;
      case 2:
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at),
                 static_cast<std::uint8_t>(kInteresting[pick(sizeof kInteresting - 1)]));
        break;
      case 3:
        if (at < b.size())
          b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
                  b.begin() + static_cast<std::ptrdiff_t>(std::min(b.size(), at + 1 + pick(16))));
        break;
      case 4: {  // duplicate a chunk
        if (b.empty()) break;
        const std::size_t from = pick(b.size()), len = std::min(b.size() - from, 1 + pick(64));
        const Bytes chunk(b.begin() + static_cast<std::ptrdiff_t>(from),
                          b.begin() + static_cast<std::ptrdiff_t>(from + len));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(std::min(at, b.size())), chunk.begin(), chunk.end());
        break;
      }
      case 5: {  // splice another seed's chunk
        const Bytes& other = seeds[pick(seeds.size())];
        if (other.empty()) break;
        const std::size_t from = pick(other.size()), len = std::min(other.size() - from, 1 + pick(256));
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(std::min(at, b.size())),
                 other.begin() + static_cast<std::ptrdiff_t>(from),
                 other.begin() + static_cast<std::ptrdiff_t>(from + len));
        break;
      }
      case 6:  // truncate
        b.resize(std::min(b.size(), at));
        break;
      default: {  // a large or odd number in place of a digit run
        static const char* const kNumbers[] = {"1e308", "-1", "0", "4294967297", "999999999999", "nan", "-0"};
        const std::string n = kNumbers[pick(std::size(kNumbers))];
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(std::min(at, b.size())), n.begin(), n.end());
        break;
      }
    }
  }
  if (b.size() > 65536) b.resize(65536);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 5.0;
  std::vector<Bytes> seeds;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seconds" && i + 1 < argc) {
      seconds = std::strtod(argv[++i], nullptr);
    } else {
      collect(arg, seeds);
    }
  }
  if (seeds.empty()) {
    std::fprintf(stderr, "fuzz smoke: no seed files found\n");
    return 1;
  }
  // Each input goes to `<target>.last-input` first: after a crash it holds the input that caused it.
  const std::string last = std::string("fuzz_smoke_") + HYDROFLEX_FUZZ_FORMAT + ".last-input";
  long long runs = 0;
  const auto execute = [&](const Bytes& b) {
    std::ofstream(last, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));  // NOLINT
    LLVMFuzzerTestOneInput(b.data(), b.size());
    ++runs;
  };
  for (const auto& s : seeds) execute(s);
  std::mt19937_64 rng(20261220);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) execute(mutate(seeds, rng));
  std::filesystem::remove(last);
  std::printf("fuzz smoke %s: %zu seeds, %lld executions in %.3g s, no crash\n", HYDROFLEX_FUZZ_FORMAT,
              seeds.size(), runs, seconds);
  return 0;
}
