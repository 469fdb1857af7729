// libFuzzer target: the MEDIT .mesh reader (versions 1-4), written back (version 2, one section
// per type, so cells are compared grouped by type) and read again.
#include "io/mesh_io.hpp"
#include "roundtrip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > nhmd::fuzz::max_input_size) return 0;
  using namespace nhmd;
  fuzz::read_write_read({reinterpret_cast<const char*>(data), size}, io::parse_medit,
                        {{"MEDIT", [](std::ostream& o, const MeshArrays& m) { io::format_medit(o, m); }, true}});
  return 0;
}
