// Malformed OFF/OBJ/STL/PLY files: each is rejected with an InputError that names the file
// (and the line where there is one), never a crash, a hang or a huge allocation.
#include <gtest/gtest.h>

#include <string>

#include "io/mesh_io.hpp"
#include "io_test_util.hpp"
#include "mesh/error.hpp"

namespace nhmd {
namespace {

struct Bad {
  const char* name;     // test name and file name (its extension picks the format)
  std::string content;
  const char* where;    // expected after the path in the message, e.g. ":3:" ("" = path only)
  const char* says;     // a fragment of the message
};

class SurfaceBadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(SurfaceBadInput, IsRejectedWithFileAndPlace) {
  const Bad& b = GetParam();
  test::TempDir dir;
  const std::string path = dir.file(b.name);
  test::write_text_file(path, b.content);
  try {
    (void)io::read_mesh(path);
    FAIL() << b.name << " was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + b.where, 0), 0u) << msg;
    EXPECT_NE(msg.find(b.says), std::string::npos) << msg;
  }
}

std::string binary_stl(std::uint32_t declared, std::size_t records) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&declared), 4);
  s.append(50 * records, '\0');
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Files, SurfaceBadInput,
    ::testing::Values(
        Bad{"empty.off", "", "", "empty"},
        Bad{"header.off", "OFX\n3 1 0\n", ":1:", "OFF header"},
        Bad{"binary.off", "OFF BINARY\n", ":1:", "binary OFF"},
        Bad{"huge.off", "OFF\n2000000000 1 0\n", ":2:", "do not fit"},
        Bad{"negative.off", "OFF\n-3 1 0\n", ":2:", "do not fit"},
        Bad{"short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", ":4:", "end of file after 2 of 3 vertices"},
        Bad{"nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", ":4:", "not finite"},
        Bad{"inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", ":4:", "not finite"},
        Bad{"word.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", ":4:", "expected a number"},
        Bad{"index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ":6:", "out of range"},
        Bad{"twogon.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", ":6:", "at least 3"},
        Bad{"missing.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", ":6:", "lists 4 vertices"},
        Bad{"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ":4:", "out of range"},
        Bad{"ahead.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", ":3:", "out of range"},
        Bad{"relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", ":4:", "out of range"},
        Bad{"curve.obj", "v 0 0 0\ncurv 0 1 1 2\n", ":2:", "unsupported OBJ statement 'curv'"},
        Bad{"vertex.obj", "v 0 0\n", ":1:", "x y z"},
        Bad{"stlsize.stl", binary_stl(5, 2), "", "declares 5 triangles"},
        Bad{"stlnan.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\n"
                          "endloop\nendfacet\nendsolid\n", ":5:", "not finite"},
        Bad{"stlquad.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                           "vertex 1 1 0\nendloop\nendfacet\nendsolid\n", ":7:", "only triangles"},
        Bad{"stlopen.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", ":4:", "end of file"},
        Bad{"garbage.stl", "hello", "", "not an STL file"},
        Bad{"noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", ":3:", "end_header"},
        Bad{"hugeply.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty double x\n"
                           "property double y\nproperty double z\nend_header\n", "", "more than the file can hold"},
        Bad{"noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", "", "lacks x"},
        Bad{"plyindex.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
            "", "out of range"},
        Bad{"plyshort.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                            "end_header\n0 0 0\n1 0 0\n          ", "", "unexpected end"},
        Bad{"plyfew.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "end_header\n0 0 0\n", "", "more than the file can hold"},
        Bad{"plyformat.ply", "ply\nformat utf8 1.0\nend_header\n", ":2:", "unknown PLY format"},
        // fuzz/regressions/surface/ply-end-header-line-without-newline: the end_header line runs
        // to the end of the file, so the binary data would start one byte past it (was a read
        // past the end of the buffer).
        Bad{"plyheaderend.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
                                "property double y\nproperty double z\nend_header\t12345678",
            "", "more than the file can hold"}),
    [](const auto& info) {
      std::string s = info.param.name;
      for (char& c : s)
        if (c == '.') c = '_';
      return s;
    });

TEST(SurfaceBadInput, MissingFileNamesIt) {
  try {
    (void)io::read_mesh("/nonexistent/dir/x.off");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.off"), std::string::npos);
  }
}

}  // namespace
}  // namespace nhmd
