// libFuzzer target: CSV number tables (core::read_number_table). Only core::InputError may come out.
#include <cstddef>
#include <cstdint>

#include "hydroflex/core/error.hpp"
#include "hydroflex/core/number_table.hpp"

#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydroflex;
  const auto path = fuzz::write_input(data, size, ".csv");
  try {
    const core::NumberTable table = core::read_number_table(path);
    if (!table.columns.empty()) (void)table.column(table.columns.front());
  } catch (const core::InputError&) {
  }
  return 0;
}
