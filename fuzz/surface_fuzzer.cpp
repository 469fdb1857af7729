// libFuzzer target: the surface readers (OFF, OBJ, STL, PLY). The first byte picks the format
// (low two bits: 0 OFF, 1 OBJ, 2 STL, 3 PLY), the rest is the file. A mesh read is written back
// in that format (ASCII, and binary for STL and PLY) and read again. Binary STL stores floats,
// so it is only written back when every coordinate is a float already.
#include <cmath>

#include "io/surface_common.hpp"
#include "roundtrip.hpp"

namespace {
using namespace nhmd;
using namespace nhmd::io::surface;

bool all_floats(const MeshArrays& m) {
  for (const auto& p : m.points)
    for (double x : p)
      if (static_cast<double>(static_cast<float>(x)) != x) return false;
  return true;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > nhmd::fuzz::max_input_size) return 0;
  const std::string_view file(reinterpret_cast<const char*>(data) + 1, size - 1);
  // As write_surface: refuse 3D cells, and lines outside OBJ, before formatting.
  auto writer = [](const char* how, bool lines_ok, auto f) {
    return fuzz::Writer{how, [=](std::ostream& o, const MeshArrays& m) {
                          require_surface(m, how, lines_ok);
                          f(o, m);
                        }};
  };
  switch (data[0] & 3) {
    case 0:
      fuzz::read_write_read(file, parse_off, {writer("OFF", false, [](std::ostream& o, const MeshArrays& m) { format_off(o, m); })});
      break;
    case 1:
      fuzz::read_write_read(file, parse_obj, {writer("OBJ", true, [](std::ostream& o, const MeshArrays& m) { format_obj(o, m); })});
      break;
    case 2:
      fuzz::read_write_read(file, parse_stl,
                            {writer("STL ASCII", false, [](std::ostream& o, const MeshArrays& m) { format_stl(o, m, false); }),
                             writer("STL binary", false, [](std::ostream& o, const MeshArrays& m) {
                               if (!all_floats(m)) throw UsageError("not all coordinates are floats");
                               format_stl(o, m, true);
                             })});
      break;
    default:
      fuzz::read_write_read(file, parse_ply,
                            {writer("PLY ASCII", false, [](std::ostream& o, const MeshArrays& m) { format_ply(o, m, false); }),
                             writer("PLY binary", false, [](std::ostream& o, const MeshArrays& m) { format_ply(o, m, true); })});
  }
  return 0;
}
