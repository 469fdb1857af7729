// Malformed MSH input: every case is rejected with InputError naming the file and a line (ASCII)
// or byte offset (binary), never a crash, a hang or a huge allocation. Table-driven cases on
// hand-written 2.2 and 4.1 files, targeted binary corruptions, and exhaustive truncations and
// byte corruptions of files nhmd writes.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "io_test_util.hpp"
#include "support/input_error.hpp"

namespace nhmd::test {
namespace {

constexpr const char* kBase22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
    "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n"
    "$Elements\n1\n1 4 2 1 1 1 2 3 4\n$EndElements\n";

constexpr const char* kBase41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
    "$Entities\n0 0 0 1\n1 0 0 0 1 1 1 1 5 0\n$EndEntities\n"
    "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n"
    "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::logic_error("test bug: '" + from + "' not in base file");
  return s.replace(p, from.size(), to);
}

std::string error_of(const std::string& data) {
  return test::input_error_of([&] { (void)io::parse_msh(data, "bad.msh"); });
}

TEST(MshMalformed, BasesAreValid) {
  EXPECT_EQ(io::parse_msh(kBase22, "a.msh").num_cells(), 1u);
  const MeshArrays m = io::parse_msh(kBase41, "b.msh");
  EXPECT_EQ(m.num_cells(), 1u);
  EXPECT_EQ(m.cell_data.at("gmsh:physical"), std::vector<std::int64_t>{5});
}

struct Case {
  const char* what;
  std::string data;
  const char* expect;  // a piece of the message
  int line;            // the line the message must name
};

TEST(MshMalformed, TableOfAsciiCases) {
  const std::string b22 = kBase22, b41 = kBase41;
  const std::vector<Case> cases = {
      {"empty file", "", "expected $MeshFormat", 1},
      {"blank file", " \n\t\r\n", "expected $MeshFormat", 3},
      {"no $MeshFormat", b22.substr(b22.find("$Nodes")), "expected $MeshFormat first", 1},
      {"version 3", replaced(b22, "2.2 0 8", "3.0 0 8"), "unsupported MSH version '3.0'", 2},
      {"4.0 data-size 4", replaced(b22, "2.2 0 8", "4 0 4"), "data-size 4 is not supported (MSH 4.0", 2},
      {"MSH 1", "$NOD\n1\n1 0 0 0\n$ENDNOD\n", "MSH 1 file", 1},
      {"2.2 data-size 4", replaced(b22, "2.2 0 8", "2.2 0 4"), "data-size 4", 2},
      {"4.1 data-size 2", replaced(b41, "4.1 0 8", "4.1 0 2"), "data-size 2", 2},
      {"file-type 2", replaced(b22, "2.2 0 8", "2.2 2 8"), "file-type 2 out of range", 2},
      {"missing $EndMeshFormat", replaced(b22, "$EndMeshFormat\n", ""), "expected $EndMeshFormat, found '$Nodes'", 3},
      {"truncated nodes", b22.substr(0, b22.find("3 0 1 0")), "declared 4 nodes cannot fit in the 17 bytes", 5},
      {"truncated elements", b22.substr(0, b22.find(" 3 4\n$EndElements")), "unexpected end of file", 13},
      {"missing $EndElements", replaced(b22, "$EndElements\n", ""), "missing $EndElements", 14},
      {"misspelt $EndNodes", replaced(b22, "$EndNodes", "$EndNode"), "expected $EndNodes, found '$EndNode'", 10},
      {"huge node count", replaced(b22, "$Nodes\n4\n", "$Nodes\n99999999999\n"), "declared 99999999999 nodes cannot fit", 5},
      {"node count > int64", replaced(b22, "$Nodes\n4\n", "$Nodes\n99999999999999999999\n"), "expected an integer", 5},
      {"negative node count", replaced(b22, "$Nodes\n4\n", "$Nodes\n-4\n"), "negative number of nodes", 5},
      {"huge element count", replaced(b22, "$Elements\n1\n", "$Elements\n123456789\n"), "declared 123456789 elements", 12},
      {"nan coordinate", replaced(b22, "2 1 0 0", "2 nan 0 0"), "not finite", 7},
      {"inf coordinate", replaced(b22, "2 1 0 0", "2 1 -inf 0"), "not finite", 7},
      {"overflowing coordinate", replaced(b22, "2 1 0 0", "2 1 0 1e999"), "out of range", 7},
      {"text coordinate", replaced(b22, "2 1 0 0", "2 1 zero 0"), "expected a number, found 'zero'", 7},
      {"node tag 0", replaced(b22, "1 0 0 0", "0 0 0 0"), "node tag 0 is not a positive tag", 6},
      {"duplicate node tag", replaced(b22, "3 0 1 0", "2 0 1 0"), "node tag 2 is defined twice", 9},
      {"element node not defined", replaced(b22, "1 1 2 3 4", "1 1 2 3 7"), "refers to node 7", 13},
      {"element node 0", replaced(b22, "1 1 2 3 4", "1 1 2 0 4"), "refers to node 0", 13},
      {"element node negative", replaced(b22, "1 1 2 3 4", "1 1 2 -3 4"), "refers to node -3", 13},
      {"second-order tet", replaced(b22, "1 4 2 1 1", "1 11 2 1 1"), "type 11 (10-node second-order tetrahedron) is second order", 13},
      {"type 0", replaced(b22, "1 4 2 1 1", "1 0 2 1 1"), "type 0 (unknown type) is not supported", 13},
      {"type huge", replaced(b22, "1 4 2 1 1", "1 4000000000 2 1 1"), "type 4000000000", 13},
      {"huge tag count", replaced(b22, "1 4 2 1 1", "1 4 2000000 1 1"), "declared 2000000 element tags", 13},
      {"too few element nodes", replaced(b22, "1 2 3 4\n", "1 2 3\n"), "expected an integer, found '$EndElements'", 14},
      {"garbage between sections", replaced(b22, "$Elements", "hello\n$Elements"), "found 'hello'", 11},
      {"stray $End", replaced(b22, "$Elements", "$EndFoo\n$Elements"), "'$EndFoo' without its opening section", 11},
      {"second $Nodes", replaced(b22, "$Elements", "$Nodes\n0\n$EndNodes\n$Elements"), "second $Nodes", 11},
      {"$Elements before $Nodes", replaced(b22, "$Nodes", "$Elements\n0\n$EndElements\n$Nodes"), "$Elements before $Nodes", 4},
      {"second $MeshFormat", replaced(b22, "$Nodes", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes"), "second $MeshFormat", 4},
      {"unknown section never ends", b22 + "$Periodic\n1\n2 3 4\n", "section $Periodic has no $EndPeriodic", 15},
      {"end marker inside a word", b22 + "$Foo\nx$EndFoo\n$EndFooBar\n", "section $Foo has no $EndFoo", 15},
      {"4.1 node blocks hold too few", replaced(b41, "$Nodes\n1 4 1 4", "$Nodes\n1 5 1 5"), "declares 5 nodes, its blocks hold 4", 18},
      {"4.1 node block too big", replaced(b41, "3 1 0 4\n", "3 1 0 5\n"), "hold more nodes than the 4", 10},
      {"4.1 more node blocks than there are", replaced(b41, "$Nodes\n1 4 1 4", "$Nodes\n2 4 1 4"), "expected an integer, found '$EndNodes'", 19},
      {"4.1 entity dimension 4", replaced(b41, "3 1 0 4\n", "4 1 0 4\n"), "entity dimension 4 out of range", 10},
      {"4.1 parametric flag 2", replaced(b41, "3 1 0 4\n", "3 1 2 4\n"), "parametric flag 2 out of range", 10},
      {"4.1 huge node count", replaced(b41, "$Nodes\n1 4 1 4", "$Nodes\n1 400000000 1 4"), "declared 400000000 nodes", 9},
      {"4.1 huge entity count", replaced(b41, "0 0 0 1\n", "0 0 0 100000000\n"), "declared 100000000 entities", 5},
      {"4.1 huge physical count", replaced(b41, "1 1 1 1 5 0", "1 1 1 99999999 5 0"), "declared 99999999 physical tags", 6},
      {"4.1 truncated entities", b41.substr(0, b41.find(" 5 0\n")), "declared 1 physical tags cannot fit", 6},
      {"4.1 truncated coordinates", [&] {
         const std::string t = replaced(b41, "0 0 1\n$EndNodes", "0.000 0.000 1.000\n$EndNodes");
         return t.substr(0, t.find(" 1.000"));
       }(), "unexpected end of file", 18},
      {"4.1 element type 9 block", replaced(b41, "3 1 4 1\n", "3 1 9 1\n"), "type 9 (6-node second-order triangle)", 22},
      {"4.1 element block > total", replaced(b41, "3 1 4 1\n", "3 1 4 2\n"), "more elements than the 1", 22},
      {"4.1 element total mismatch", replaced(b41, "$Elements\n1 1 1 1", "$Elements\n1 2 1 1"), "declares 2 elements, its blocks hold 1", 23},
      {"4.1 element node missing", replaced(b41, "1 1 2 3 4\n", "1 1 2 3 5\n"), "refers to node 5", 23},
      {"4.1 coordinate nan", replaced(b41, "0 1 0\n", "0 NaN 0\n"), "not finite", 17},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string msg = error_of(c.data);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "message: " << msg;
    EXPECT_EQ(msg.rfind(fmt::format("bad.msh:{}: ", c.line), 0), 0u) << "message: " << msg;
  }
}

// ---- binary ---------------------------------------------------------------------------

std::string written(const char* version, bool binary) {
  std::ostringstream os;
  io::format_msh(os, one_cell_of_each_type(), version, binary);
  return os.str();
}

template <class T>
std::string poke(std::string s, std::size_t at, T v) {
  std::memcpy(s.data() + at, &v, sizeof(T));
  return s;
}

struct BinaryCase {
  const char* what;
  std::string data;
  const char* expect;
};

TEST(MshMalformed, TableOfBinaryCases) {
  const std::string b22 = written("2.2", true), b41 = written("4.1", true);
  const std::size_t fmt22 = b22.find("2.2 1 8\n") + 8, fmt41 = b41.find("4.1 1 8\n") + 8;
  const std::size_t nodes22 = b22.find("$Nodes\n32\n") + 10;   // first node: int tag, 3 doubles
  const std::size_t elems22 = b22.find("$Elements\n7\n") + 12;  // first block header: type, count, ntags
  const std::size_t nodes41 = b41.find("$Nodes\n") + 7;        // 4 size_t, then the block header
  const std::size_t coords41 = nodes41 + 32 + 20 + 32 * 8;     // after the header, block header, 32 tags
  const std::size_t elems41 = b41.find("$Elements\n") + 10;
  const std::vector<BinaryCase> cases = {
      {"endianness int 2", poke(b22, fmt22, std::int32_t{2}), "endianness check integer is 2"},
      {"2.2 nan coordinate", poke(b22, nodes22 + 4 + 8, std::numeric_limits<double>::quiet_NaN()), "not finite"},
      {"2.2 inf coordinate", poke(b22, nodes22 + 4, -std::numeric_limits<double>::infinity()), "not finite"},
      {"2.2 node tag 0", poke(b22, nodes22, std::int32_t{0}), "node tag 0 is not a positive tag"},
      {"2.2 type 12 block", poke(b22, elems22, std::int32_t{12}), "type 12 (27-node second-order hexahedron)"},
      {"2.2 block count too big", poke(b22, elems22 + 4, std::int32_t{8}), "element block of 8 elements"},
      {"2.2 block count 0", poke(b22, elems22 + 4, std::int32_t{0}), "element block of 0 elements"},
      {"2.2 huge tag count", poke(b22, elems22 + 8, std::int32_t{1 << 30}), "cannot fit"},
      {"2.2 negative tag count", poke(b22, elems22 + 8, std::int32_t{-1}), "negative number of element tags"},
      {"2.2 node not defined", poke(b22, elems22 + 12 + 12, std::int32_t{33}), "refers to node 33"},
      {"4.1 endianness garbage", poke(b41, fmt41, std::int32_t{0x12345678}), "endianness check"},
      {"4.1 huge node count", poke(b41, nodes41 + 8, std::uint64_t{1} << 40), "cannot fit"},
      {"4.1 huge block count", poke(b41, nodes41, std::uint64_t{1} << 60), "cannot fit"},
      {"4.1 node block dim 7", poke(b41, nodes41 + 32, std::int32_t{7}), "entity dimension 7"},
      {"4.1 parametric 5", poke(b41, nodes41 + 40, std::int32_t{5}), "parametric flag 5"},
      {"4.1 node tag 0", poke(b41, nodes41 + 52, std::uint64_t{0}), "node tag 0 is not a positive tag"},
      {"4.1 duplicate node tag", poke(b41, nodes41 + 60, std::uint64_t{1}), "node tag 1 is defined twice"},
      {"4.1 nan coordinate", poke(b41, coords41 + 16, std::numeric_limits<double>::signaling_NaN()), "not finite"},
      {"4.1 huge element blocks", poke(b41, elems41, std::uint64_t{1} << 50), "cannot fit"},
      {"4.1 element type 14", poke(b41, elems41 + 32 + 8, std::int32_t{14}), "type 14 (14-node second-order pyramid)"},
      {"4.1 element count huge", poke(b41, elems41 + 32 + 12, std::uint64_t{1} << 33), "more elements than the 7"},
      {"4.1 element node huge", poke(b41, elems41 + 32 + 20 + 8, std::uint64_t{1} << 63), "refers to node"},
  };
  for (const BinaryCase& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string msg = error_of(c.data);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "message: " << msg;
    EXPECT_EQ(msg.rfind("bad.msh: byte ", 0), 0u) << "message: " << msg;
  }
}

// Every prefix of every variant either parses (it ends at a section boundary) or throws
// InputError; a prefix that cuts the $Elements section must throw.
TEST(MshMalformed, EveryTruncationIsRejectedOrValid) {
  for (const char* version : {"4.1", "2.2"}) {
    for (bool binary : {false, true}) {
      SCOPED_TRACE(fmt::format("{} {}", version, binary ? "binary" : "ascii"));
      const std::string full = written(version, binary);
      const std::size_t elements_begin = full.find("$Elements");
      const std::size_t elements_end = full.find("$EndElements") + std::strlen("$EndElements");
      std::size_t rejected = 0;
      for (std::size_t n = 0; n < full.size(); ++n) {
        bool threw = false;
        try {
          (void)io::parse_msh(std::string_view(full).substr(0, n), "cut.msh");
        } catch (const InputError&) {
          threw = true;
        }
        if (n > elements_begin && n < elements_end) {
          EXPECT_TRUE(threw) << "prefix of " << n << " bytes was accepted";
        }
        rejected += threw;
      }
      EXPECT_GT(rejected, full.size() / 2);
    }
  }
}

// Corrupting any single byte (to 0x00, 0xFF, '9' or '$') never crashes or throws anything but
// InputError; the parse either fails cleanly or yields a mesh that validate_arrays accepts.
TEST(MshMalformed, EveryByteCorruptionIsHandled) {
  for (const char* version : {"4.1", "2.2"}) {
    for (bool binary : {false, true}) {
      SCOPED_TRACE(fmt::format("{} {}", version, binary ? "binary" : "ascii"));
      const std::string full = written(version, binary);
      for (std::size_t i = 0; i < full.size(); ++i) {
        for (char c : {'\0', '\xff', '9', '$'}) {
          std::string s = full;
          s[i] = c;
          try {
            const MeshArrays m = io::parse_msh(s, "flip.msh");
            validate_arrays(m, "corrupted read");
          } catch (const InputError&) {
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace nhmd::test
