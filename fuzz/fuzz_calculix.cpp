// libFuzzer target: CalculiX results, the .frd reader or the mode-shape CSV reader
// (HYDROFLEX_FUZZ_FORMAT: frd, modes_csv). Only core::InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hydroflex/core/error.hpp"
#include "hydroflex/structure/calculix_modes.hpp"

#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydroflex;
  const std::string format = HYDROFLEX_FUZZ_FORMAT;
  const auto path = fuzz::write_input(data, size, format == "frd" ? ".frd" : ".csv");
  try {
    const structure::FeModes modes =
        format == "frd" ? structure::read_frd(path) : structure::read_modes_csv(path);
    if (!modes.elements.empty() && modes.num_modes() > 0) {
      const structure::ModeInterpolator interpolator(modes);
      (void)interpolator.at(core::Vec3(0.0, 0.0, 0.0));
    }
  } catch (const core::InputError&) {
  }
  return 0;
}
