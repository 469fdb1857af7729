// Bad input for the VTK readers (.vtk and .vtu): a table of malformed files, each rejected with
// InputError naming the file and the line or byte offset; then every truncation and seeded
// random byte damage of valid files (ASCII and binary, both formats): InputError or a valid
// mesh, never another exception, a crash or a hang (run under the sanitizers too).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <random>
#include <sstream>

#include "io/base64.hpp"
#include "io/mesh_io.hpp"
#include "io/zlib_util.hpp"
#include "io_test_util.hpp"
#include "mesh/error.hpp"

namespace nhmd::test {
namespace {

struct Bad {
  const char* what;
  bool vtu;
  std::string content;
  const char* message;   // must appear in the error
  const char* location;  // "file:LINE:" or "byte" must appear too
};

const std::string kHead = "# vtk DataFile Version 4.2\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n";
const std::string kTet = kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";

std::string vtu(const std::string& piece_body, const std::string& file_attrs = "", const std::string& piece_attrs =
                                                                                        "NumberOfPoints=\"4\" NumberOfCells=\"1\"") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\"" + file_attrs +
         ">\n<UnstructuredGrid>\n<Piece " + piece_attrs + ">\n" + piece_body + "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}
const std::string kPts = "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n";
std::string cells(const std::string& conn, const std::string& offs, const std::string& types) {
  return "<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + conn +
         "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offs +
         "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types + "</DataArray>\n</Cells>\n";
}
const std::string kCells = cells("0 1 2 3", "4", "10");

// One binary DataArray with a hand-made payload (base64 of header + data, as VTK writes it).
std::string b64_array(const std::string& attrs, const std::string& payload) {
  return "<DataArray " + attrs + " format=\"binary\">" + io::base64_encode(payload) + "</DataArray>\n";
}
template <class T>
std::string bytes_of(std::initializer_list<T> v) {
  std::string s;
  for (T x : v) s.append(reinterpret_cast<const char*>(&x), sizeof(T));
  return s;
}

std::vector<Bad> bad_inputs() {
  std::vector<Bad> t = {
      // ---- legacy .vtk
      {"empty file", false, "", "not a legacy VTK file", ":1:"},
      {"not vtk", false, "hello\n", "not a legacy VTK file", ":1:"},
      {"version 6", false, "# vtk DataFile Version 6.0\nt\nASCII\n", "unsupported legacy VTK version", ":1:"},
      {"no title", false, "# vtk DataFile Version 4.2\n", "no title line", ":2:"},
      {"bad format word", false, "# vtk DataFile Version 4.2\nt\nTEXT\n", "expected ASCII or BINARY", ":3:"},
      {"polydata", false, "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\n", "DATASET POLYDATA is not supported", ":4:"},
      {"no dataset", false, "# vtk DataFile Version 4.2\nt\nASCII\nPOINTS 0 double\n", "no DATASET", "bad.vtk"},
      {"no points", false, kHead, "no POINTS section", "bad.vtk"},
      {"point count past indices", false, kHead + "POINTS 99999999999 double\n0 0 0\n", "too large for this build", ":5:"},
      {"huge point count", false, kHead + "POINTS 999999999 double\n0 0 0\n", "cannot fit", ":5:"},
      {"negative count", false, kHead + "POINTS -1 double\n", "non-negative integer", ":5:"},
      {"bad point type", false, kHead + "POINTS 1 quaternion\n0 0 0\n", "unsupported data type 'quaternion'", ":5:"},
      {"points short", false, kHead + "POINTS 2 double\n0 0 0 1 0\n", "cannot fit", ":5:"},
      {"points truncated", false, kHead + "POINTS 2 double\n0 0 0 1 0\n" + std::string(30, ' '), "unexpected end of file", ":7:"},
      {"nan coordinate", false, kHead + "POINTS 1 double\n0 nan 0\n", "not finite", ":6:"},
      {"inf coordinate", false, kHead + "POINTS 1 double\n0 0 -inf\n", "not finite", ":6:"},
      {"overflowing coordinate", false, kHead + "POINTS 1 double\n0 0 1e999\n", "out of range", ":6:"},
      {"word as coordinate", false, kHead + "POINTS 1 double\n0 x 0\n", "expected a number", ":6:"},
      {"node index too large", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 4\nCELL_TYPES 1\n10\n",
       "node index 4 out of range", ":8:"},
      {"negative node index", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 -2 3\n", "node index -2", ":8:"},
      {"cells size too small", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 4\n4 0 1 2 3\n", "does not fit", ":8:"},
      {"cells size too large", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 9999999\n4 0 1 2 3\n", "cannot fit", ":7:"},
      {"cells size mismatch", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 6\n4 0 1 2 3 0\nCELL_TYPES 1\n10\n",
       "differs from the 5 values", ":7:"},
      {"missing cell types", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n", "CELLS without CELL_TYPES", ":7:"},
      {"cell type count", false, kTet + "", "", ""},  // placeholder, replaced below
      {"quadratic cell", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n24\n",
       "VTK cell type 24 (quadratic tetra) is second order: nhmd holds the seven linear cell types; read with --linear", ":10:"},
      {"unknown cell type", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n99\n",
       "VTK cell type 99 (unknown)", ":10:"},
      {"polygon", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n7\n",
       "VTK cell type 7 (polygon)", ":10:"},
      {"wrong node count", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n",
       "tetra cell must have 4 nodes, has 3", ":7:"},
      {"cell data count", false, kTet + "CELL_DATA 2\nSCALARS a int 1\nLOOKUP_TABLE default\n1 2\n", "has 2 values for 1 cells", "bad.vtk"},
      {"cell data not int", false, kTet + "CELL_DATA 1\nSCALARS a int 1\nLOOKUP_TABLE default\n1.5\n", "expected an integer", ":14:"},
      {"scalars outside data", false, kTet + "SCALARS a int 1\n1\n", "outside CELL_DATA or POINT_DATA", ":11:"},
      {"duplicate points", false, kTet + "POINTS 1 double\n0 0 0\n", "second POINTS", ":11:"},
      {"5.1 offsets not from 0", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 4\nOFFSETS vtktypeint64\n1 4\n",
       "must be non-decreasing from 0", ":9:"},
      {"5.1 offsets decreasing", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 3 4\nOFFSETS vtktypeint64\n0 4 3\n",
       "must be non-decreasing", ":9:"},
      {"5.1 last offset", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 5\nOFFSETS vtktypeint64\n0 4\n",
       "differs from the connectivity size", ":9:"},
      {"5.1 no connectivity", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 4\nOFFSETS vtktypeint64\n0 4\nCELL_TYPES 1\n10\n",
       "expected CONNECTIVITY", ":10:"},
      {"5.1 float offsets", false, kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 4\nOFFSETS double\n0 4\n",
       "OFFSETS must be an integer array", ":8:"},
      {"binary points truncated", false, "# vtk DataFile Version 4.2\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 2 double\n" +
                                             std::string(40, '\0'), "cannot fit", "byte 78"},
      {"binary unknown section", false, "# vtk DataFile Version 4.2\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\nWHATEVER 3\n",
       "unknown section 'WHATEVER'", ":5:"},
      {"huge field", false, kTet + "CELL_DATA 1\nFIELD f 99999999\n", "more than the file can hold", ":12:"},
      // ---- .vtu
      {"vtu empty", true, "", "no <VTKFile>", "bad.vtu"},
      {"vtu not xml", true, "just text\n", "no <VTKFile>", "bad.vtu"},
      {"vtu polydata", true, "<VTKFile type=\"PolyData\">", "VTKFile type 'PolyData' is not supported", ":1:"},
      {"vtu unterminated tag", true, "<VTKFile type=\"UnstructuredGrid\"", "unterminated tag", ":1:"},
      {"vtu unquoted attribute", true, "<VTKFile type=UnstructuredGrid>", "must be quoted", ":1:"},
      {"vtu unknown entity", true, "<VTKFile type=\"Unstructured&bogus;\">", "unknown entity", ":1:"},
      {"vtu mismatched close", true, "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid></VTKFile>", "unexpected </VTKFile>", ":1:"},
      {"vtu truncated", true, "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>\n<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\">",
       "unexpected end of file inside <Piece>", "bad.vtu"},
      {"vtu no piece counts", true, vtu("", "", "NumberOfPoints=\"4\""), "no NumberOfCells attribute", ":4:"},
      {"vtu bad count", true, vtu("", "", "NumberOfPoints=\"-4\" NumberOfCells=\"0\""), "not a valid count", ":4:"},
      {"vtu lzma", true, vtu(kPts + kCells, " compressor=\"vtkLZMADataCompressor\""), "vtkLZMADataCompressor", ":2:"},
      {"vtu header type", true, vtu(kPts + kCells, " header_type=\"UInt16\""), "header_type 'UInt16'", ":2:"},
      {"vtu byte order", true, vtu(kPts + kCells, " byte_order=\"Middle\""), "byte_order 'Middle'", ":2:"},
      {"vtu no points array", true, vtu(kCells), "no <Points> DataArray", ":4:"},
      {"vtu no cells", true, vtu(kPts), "lacks a connectivity", ":4:"},
      {"vtu too few points", true, vtu("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1" + std::string(30, ' ') + "</DataArray></Points>\n" + kCells),
       "text ends early", ":5:"},
      {"vtu too many points", true, vtu("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1 7</DataArray></Points>\n" + kCells),
       "more than the 12 values", ":5:"},
      {"vtu point count past indices", true, vtu(kPts + kCells, "", "NumberOfPoints=\"100000000000\" NumberOfCells=\"1\""), "too many points", ":4:"},
      {"vtu huge point count", true, vtu(kPts + kCells, "", "NumberOfPoints=\"100000000\" NumberOfCells=\"1\""), "cannot fit", ":5:"},
      {"vtu 2 components", true, vtu("<Points><DataArray type=\"Float64\" NumberOfComponents=\"2\" format=\"ascii\">0 0 1 0 0 1 1 1</DataArray></Points>\n" + kCells),
       "points need 3 components", ":5:"},
      {"vtu nan point", true, vtu("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 NaN 0 0 0 1</DataArray></Points>\n" + kCells),
       "not finite", ":5:"},
      {"vtu bad type", true, vtu("<Points><DataArray type=\"Float128\" NumberOfComponents=\"3\" format=\"ascii\"></DataArray></Points>\n" + kCells),
       "unsupported type 'Float128'", ":5:"},
      {"vtu bad format", true, vtu("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"hex\"></DataArray></Points>\n" + kCells),
       "unknown format 'hex'", ":5:"},
      {"vtu node out of range", true, vtu(kPts + cells("0 1 2 4", "4", "10")), "node index 4 out of range", ":7:"},
      {"vtu negative node", true, vtu(kPts + cells("0 1 -2 3", "4", "10")), "node index -2 out of range", ":7:"},
      {"vtu decreasing offsets", true, vtu(kPts + cells("0 1 2 3", "4 3", "10 10"), "", "NumberOfPoints=\"4\" NumberOfCells=\"2\""),
       "smaller than the previous", ":8:"},
      {"vtu offsets vs type", true, vtu(kPts + cells("0 1 2", "3", "10")), "tetra cell must have 4 nodes, offsets give 3", ":9:"},
      {"vtu quadratic", true, vtu(kPts + cells("0 1 2 3", "4", "23")), "VTK cell type 23 (quadratic quad)", ":9:"},
      {"vtu float connectivity", true,
       vtu(kPts + "<Cells>\n<DataArray type=\"Float64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n"
                  "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
                  "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>\n</Cells>\n"),
       "must be an integer array", ":7:"},
      {"vtu bad base64 char", true, vtu("<Points>" + std::string("<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">AAAA*AAA</DataArray>") + "</Points>\n" + kCells),
       "invalid character '*'", "byte"},
      {"vtu short base64", true, vtu("<Points>" + b64_array("type=\"Float64\" NumberOfComponents=\"3\"", bytes_of<std::uint64_t>({96}) + std::string(40, 'x')) + "</Points>\n" + kCells, " header_type=\"UInt64\""),
       "needs 96 bytes", ":5:"},
      {"vtu header size mismatch", true, vtu("<Points>" + b64_array("type=\"Float64\" NumberOfComponents=\"3\"", bytes_of<std::uint32_t>({8}) + std::string(8, 'x')) + "</Points>\n" + kCells),
       "block holds 8 bytes", ":5:"},
      {"vtu appended without data", true, vtu("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points>\n" + kCells),
       "no AppendedData", ":5:"},
      {"vtu appended offset past end", true,
       "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"0\">\n"
       "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"500\"/></Points>\n"
       "</Piece></UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_abc\n</AppendedData></VTKFile>",
       "offset 500 is past the end", ":2:"},
      {"vtu appended no underscore", true,
       "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid></UnstructuredGrid>\n<AppendedData encoding=\"raw\">abc</AppendedData></VTKFile>",
       "must start with '_'", ":2:"},
      {"vtu appended encoding", true,
       "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid></UnstructuredGrid>\n<AppendedData encoding=\"hex\">_abc</AppendedData></VTKFile>",
       "encoding 'hex'", ":2:"},
  };
  // Compressed blocks: a header claiming more than deflate can produce, a corrupt stream, and a
  // stream that inflates to more than it should.
  const std::string points(96, '\0');
  const std::string z = io::zlib_deflate(points);
  auto zfile = [&](std::uint32_t nblocks, std::uint32_t block, std::uint32_t last, const std::string& compressed,
                   std::uint32_t csize) {
    // VTK layout: base64(header) then base64(compressed blocks), one after the other.
    const std::string text = io::base64_encode(bytes_of<std::uint32_t>({nblocks, block, last, csize})) + io::base64_encode(compressed);
    return vtu("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" + text +
                   "</DataArray></Points>\n" + kCells, " compressor=\"vtkZLibDataCompressor\"");
  };
  t.push_back({"vtu zlib bomb claim", true,
               vtu("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">" +
                       io::base64_encode(bytes_of<std::uint32_t>({1, 96, 96, 0})) +
                       "</DataArray></Points>\n" + kCells, " compressor=\"vtkZLibDataCompressor\"", "NumberOfPoints=\"4\" NumberOfCells=\"1\""),
               "cannot inflate", "bad.vtu"});
  t.push_back({"vtu corrupt zlib", true, zfile(1, 96, 96, std::string(z.size(), 'Q'), static_cast<std::uint32_t>(z.size())),
               "corrupt zlib data", "byte"});
  t.push_back({"vtu zlib longer than header says", true, zfile(1, 48, 48, z, static_cast<std::uint32_t>(z.size())),
               "compressed blocks hold 48 bytes", ":5:"});
  t.push_back({"vtu zlib block size past data", true, zfile(1, 96, 96, z, 100000), "longer than the data", ":5:"});
  t.push_back({"vtu zlib truncated stream", true, zfile(1, 96, 96, z.substr(0, z.size() / 2), static_cast<std::uint32_t>(z.size() / 2)),
               "truncated", "byte"});
  // Replace the placeholder with a real case: CELL_TYPES count differing from CELLS.
  for (Bad& b : t)
    if (std::string(b.what) == "cell type count") {
      b.content = kHead + "POINTS 4 double\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 2\n10 10\n";
      b.message = "CELL_TYPES count 2 differs";
      b.location = ":9:";
    }
  return t;
}

TEST(VtkMalformed, EveryBadInputIsRejectedWithItsLocation) {
  int n = 0;
  for (const Bad& b : bad_inputs()) {
    SCOPED_TRACE(b.what);
    const std::string file = b.vtu ? "bad.vtu" : "bad.vtk";
    try {
      const MeshArrays m = b.vtu ? io::parse_vtu(b.content, file) : io::parse_vtk(b.content, file);
      ADD_FAILURE() << "accepted: " << b.content;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(b.message), std::string::npos) << msg;
      EXPECT_NE(msg.find(b.location), std::string::npos) << msg;
      EXPECT_EQ(msg.rfind(file, 0), 0u) << msg;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw a non-InputError: " << e.what();
    }
    ++n;
  }
  EXPECT_GE(n, 70);
}

// Valid files of every flavour: whatever damage is done to them, the reader either rejects
// them with InputError or returns arrays that pass validate_arrays.
std::vector<std::pair<std::string, std::string>> valid_files() {
  MeshArrays m = one_cell_of_each_type();
  m.cell_data["tag"] = {1, 2, 3, 4, 5, 6, 7};
  std::vector<std::pair<std::string, std::string>> files;
  for (bool binary : {false, true}) {
    std::ostringstream a, b;
    io::format_vtk(a, m, binary);
    io::format_vtu(b, m, binary);
    files.emplace_back("f.vtk", a.str());
    files.emplace_back("f.vtu", b.str());
  }
  // A compressed appended-raw file as VTK writes them.
  std::string raw;
  auto zblock = [&](const std::string& data) {
    const std::string z = io::zlib_deflate(data);
    return bytes_of<std::uint32_t>({1, static_cast<std::uint32_t>(data.size()), static_cast<std::uint32_t>(data.size()),
                                    static_cast<std::uint32_t>(z.size())}) + z;
  };
  std::string pts;
  for (double x : {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) pts.append(reinterpret_cast<const char*>(&x), 8);
  const std::string a0 = zblock(pts), a1 = zblock(bytes_of<std::int64_t>({0, 1, 2, 3})), a2 = zblock(bytes_of<std::int64_t>({4})),
                    a3 = zblock(std::string(1, '\x0a'));
  files.emplace_back(
      "z.vtu",
      fmt::format("<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\" compressor=\"vtkZLibDataCompressor\">\n"
                  "<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
                  "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points>\n"
                  "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n"
                  "<DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n"
                  "<DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{}\"/></Cells>\n"
                  "</Piece></UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_",
                  a0.size(), a0.size() + a1.size(), a0.size() + a1.size() + a2.size()) +
          a0 + a1 + a2 + a3 + "\n</AppendedData>\n</VTKFile>\n");
  return files;
}

void expect_rejected_or_valid(const std::string& name, const std::string& content, const std::string& what) {
  try {
    const MeshArrays m = name.ends_with(".vtu") ? io::parse_vtu(content, name) : io::parse_vtk(content, name);
    validate_arrays(m, name);
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": threw a non-InputError: " << e.what();
  }
}

TEST(VtkMalformed, ValidFilesParseAndEveryTruncationIsHandled) {
  for (const auto& [name, content] : valid_files()) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(validate_arrays(name.ends_with(".vtu") ? io::parse_vtu(content, name) : io::parse_vtk(content, name), name));
    for (std::size_t cut = 0; cut < content.size(); ++cut)
      expect_rejected_or_valid(name, content.substr(0, cut), fmt::format("cut at {}", cut));
  }
}

TEST(VtkMalformed, RandomByteDamageIsHandled) {
  const std::uint32_t seed = 20261213;
  std::mt19937 rng(seed);
  for (const auto& [name, content] : valid_files()) {
    SCOPED_TRACE(fmt::format("{} seed {}", name, seed));
    for (int trial = 0; trial < 400; ++trial) {
      std::string d = content;
      const int hits = 1 + static_cast<int>(rng() % 3);
      for (int h = 0; h < hits; ++h) {
        const std::size_t at = rng() % d.size();
        switch (rng() % 4) {
          case 0: d[at] = static_cast<char>(rng() & 0xff); break;
          case 1: d[at] = "0123456789-.e <>\"/_="[rng() % 20]; break;
          case 2: d.erase(at, 1 + rng() % 8); break;
          default: d.insert(at, std::string(1 + rng() % 3, "9 \n-"[rng() % 4])); break;
        }
        if (d.empty()) d = "x";
      }
      expect_rejected_or_valid(name, d, fmt::format("trial {}", trial));
    }
  }
}

}  // namespace
}  // namespace nhmd::test
