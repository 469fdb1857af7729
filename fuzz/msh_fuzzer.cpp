// libFuzzer target: the Gmsh MSH reader (2.2 and 4.1, ASCII and binary; with --linear), written back in the
// four forms and read again.
#include "io/mesh_io.hpp"
#include "roundtrip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > nhmd::fuzz::max_input_size) return 0;
  using namespace nhmd;
  auto writer = [](const char* how, const char* version, bool binary) {
    return fuzz::Writer{how, [=](std::ostream& o, const MeshArrays& m) { io::format_msh(o, m, version, binary); }};
  };
  fuzz::read_write_read({reinterpret_cast<const char*>(data), size}, [](std::string_view d, const std::string& n) { return io::parse_msh(d, n, {.linear = true}); },
                        {writer("MSH 4.1 ASCII", "4.1", false), writer("MSH 4.1 binary", "4.1", true),
                         writer("MSH 2.2 ASCII", "2.2", false), writer("MSH 2.2 binary", "2.2", true)});
  return 0;
}
