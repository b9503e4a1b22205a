// libFuzzer target: the case-file reader (YAML parsing, duplicate keys, nesting and alias limits)
// and its accessors on whatever the bytes hold. Only core::InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hydroflex/core/error.hpp"
#include "hydroflex/io/case_reader.hpp"

#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydroflex;
  const auto path = fuzz::write_input(data, size, ".yaml");
  try {
    auto doc = io::CaseDocument::load(path);
    auto root = doc.root();
    (void)root.text("case", "");
    auto section = root.section("section");
    (void)section.number("deadrise_deg", 30.0, io::NumberRange::open(0.0, 90.0));
    (void)section.number_list("offsets", io::NumberRange::any());
    (void)section.integer("points", 3, 0, 100);
    for (auto& item : root.section_list("sensors")) (void)item.text("name", "");
    (void)root.text_list("dofs");
    root.finish();
    (void)doc.resolved_text();
    doc.throw_if_problems();
  } catch (const core::InputError&) {
  }
  return 0;
}
