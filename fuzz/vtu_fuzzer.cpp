// libFuzzer target: the VTU reader (ASCII, base64, appended, zlib; with --linear), written back in ASCII and
// binary and read again.
#include "io/mesh_io.hpp"
#include "roundtrip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > nhmd::fuzz::max_input_size) return 0;
  using namespace nhmd;
  fuzz::read_write_read(
      {reinterpret_cast<const char*>(data), size}, [](std::string_view d, const std::string& n) { return io::parse_vtu(d, n, {.linear = true}); },
      {{"VTU ASCII", [](std::ostream& o, const MeshArrays& m) { io::format_vtu(o, m, false); }},
       {"VTU binary", [](std::ostream& o, const MeshArrays& m) { io::format_vtu(o, m, true); }}});
  return 0;
}
