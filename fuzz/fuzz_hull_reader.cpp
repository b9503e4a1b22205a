// libFuzzer target: one hull reader (HYDROFLEX_FUZZ_FORMAT: stl, gdf, hst, vtk, offsets) on any
// bytes, then the mesh checks a case runs on what it read. Only core::InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hydroflex/core/error.hpp"
#include "hydroflex/geometry/mesh_readers.hpp"

#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydroflex;
  const std::string format = HYDROFLEX_FUZZ_FORMAT;
  const auto path = fuzz::write_input(data, size, format == "offsets" ? ".csv" : "." + format);
  try {
    const geometry::HullMesh mesh =
        geometry::read_hull_mesh(path, *geometry::hull_format_from_string(format));
    (void)mesh.check();
    (void)mesh.bounding_box();
  } catch (const core::InputError&) {
  }
  return 0;
}
