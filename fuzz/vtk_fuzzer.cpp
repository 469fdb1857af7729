// libFuzzer target: the VTK legacy reader (4.2 and 5.1, ASCII and binary; --linear, so that
// second-order cells are read too), written back in
// ASCII and binary and read again.
#include "io/mesh_io.hpp"
#include "roundtrip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > nhmd::fuzz::max_input_size) return 0;
  using namespace nhmd;
  fuzz::read_write_read(
      {reinterpret_cast<const char*>(data), size}, [](std::string_view d, const std::string& n) { return io::parse_vtk(d, n, {.linear = true}); },
      {{"VTK ASCII", [](std::ostream& o, const MeshArrays& m) { io::format_vtk(o, m, false); }},
       {"VTK binary", [](std::ostream& o, const MeshArrays& m) { io::format_vtk(o, m, true); }}});
  return 0;
}
