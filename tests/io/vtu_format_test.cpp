// VTU (.vtu): round trips of every cell type (ASCII and base64 binary, bit-exact coordinates and
// cell data), and files written by VTK 9.1 itself (vtkXMLUnstructuredGridWriter with block size
// 64, so compressed arrays span several blocks; vtkUnstructuredGridWriter for legacy 4.2/5.1):
// ascii, inline binary, appended raw and base64, zlib, UInt32/UInt64 headers. They hold a VTK
// wedge (0 2 1 3 5 4), a tetra, a vertex (dropped), int cell data, float cell data (skipped) and
// a 3-component point array (skipped), with <InformationKey> children after some arrays' data.
#include <gtest/gtest.h>

#include <sstream>

#include "io/mesh_io.hpp"
#include "io_test_util.hpp"

namespace nhmd::test {
namespace {

TEST(Vtu, RoundTripsEveryCellTypeBitExactly) {
  MeshArrays m = one_cell_of_each_type();
  m.points[0] = {0.1 + 0.2, 1.0 / 3.0, -2.0 / 7.0};
  m.points[1][0] = 5e-324;
  m.points[3][2] = -0.0;
  m.cell_data["gmsh:physical"] = {1, 2, 3, -4, 5, 6, 7};
  m.cell_data["a \"quoted\" <name> & more"] = {0, std::int64_t{1} << 40, -3, 3, 4, 5, 6};
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    std::ostringstream s;
    io::format_vtu(s, m, binary);
    EXPECT_NE(s.str().find(binary ? "format=\"binary\"" : "format=\"ascii\""), std::string::npos);
    EXPECT_TRUE(same_mesh(io::parse_vtu(s.str(), "rt.vtu"), m));
    std::ostringstream e;
    io::format_vtu(e, MeshArrays{}, binary);
    EXPECT_TRUE(same_mesh(io::parse_vtu(e.str(), "empty.vtu"), MeshArrays{}));
  }
}

TEST(Vtu, WritesTheWedgeInVtkOrder) {
  MeshArrays m;
  for (int i = 0; i < 6; ++i) m.points.push_back({double(i), 0, 0});
  m.add_cell(CellType::prism, {0, 1, 2, 3, 4, 5});
  std::ostringstream s;
  io::format_vtu(s, m, false);
  EXPECT_NE(s.str().find(" 0 2 1 3 5 4\n"), std::string::npos) << s.str();
}

struct Fixture {
  const char* name;
  std::string content;
};

// clang-format off
const Fixture kVtkWritten[] = {
{"vtk_ascii_none_64.vtu", R"VTK(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <UnstructuredGrid>
    <Piece NumberOfPoints="10" NumberOfCells="3">
      <PointData>
        <DataArray type="Float64" Name="temp" NumberOfComponents="3" format="ascii" RangeMin="0" RangeMax="33.67491648096547">
          0 0 0 1 2 3
          2 4 6 3 6 9
          4 8 12 5 10 15
          6 12 18 7 14 21
          8 16 24 9 18 27
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              33.674916481
            </Value>
          </InformationKey>
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Int32" Name="gmsh:physical" format="ascii" RangeMin="-6" RangeMax="7">
          5 -6 7
        </DataArray>
        <DataArray type="Float64" Name="quality" format="ascii" RangeMin="0.25" RangeMax="1">
          0.5 0.25 1
        </DataArray>
      </CellData>
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="ascii" RangeMin="0" RangeMax="2.7184554438136375">
          0 0 0 1 0 0
          0 1 0 0 0 1
          1 0 1 0 1 1
          0.1 0.2 0.3 2.5 0.1 0.2
          0.3 2.7 0.1 0.2 0.1 0.3333333333333333
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              2.7184554438
            </Value>
          </InformationKey>
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii" RangeMin="0" RangeMax="9">
          0 2 1 3 5 4
          6 7 8 9 9
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii" RangeMin="6" RangeMax="11">
          6 10 11
        </DataArray>
        <DataArray type="UInt8" Name="types" format="ascii" RangeMin="1" RangeMax="13">
          13 10 1
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)VTK"},
{"vtk_binary_none_32.vtu", R"VTK(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian" header_type="UInt32">
  <UnstructuredGrid>
    <Piece NumberOfPoints="10" NumberOfCells="3">
      <PointData>
        <DataArray type="Float64" Name="temp" NumberOfComponents="3" format="binary" RangeMin="0" RangeMax="33.67491648096547">
          8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAPA/AAAAAAAAAEAAAAAAAAAIQAAAAAAAAABAAAAAAAAAEEAAAAAAAAAYQAAAAAAAAAhAAAAAAAAAGEAAAAAAAAAiQAAAAAAAABBAAAAAAAAAIEAAAAAAAAAoQAAAAAAAABRAAAAAAAAAJEAAAAAAAAAuQAAAAAAAABhAAAAAAAAAKEAAAAAAAAAyQAAAAAAAABxAAAAAAAAALEAAAAAAAAA1QAAAAAAAACBAAAAAAAAAMEAAAAAAAAA4QAAAAAAAACJAAAAAAAAAMkAAAAAAAAA7QA==
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              33.674916481
            </Value>
          </InformationKey>
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Int32" Name="gmsh:physical" format="binary" RangeMin="-6" RangeMax="7">
          DAAAAAUAAAD6////BwAAAA==
        </DataArray>
        <DataArray type="Float64" Name="quality" format="binary" RangeMin="0.25" RangeMax="1">
          GAAAAAAAAAAAAOA/AAAAAAAA0D8AAAAAAADwPw==
        </DataArray>
      </CellData>
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="binary" RangeMin="0" RangeMax="2.7184554438136375">
          8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAPA/AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA8D8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAADwPwAAAAAAAPA/AAAAAAAAAAAAAAAAAADwPwAAAAAAAAAAAAAAAAAA8D8AAAAAAADwP5qZmZmZmbk/mpmZmZmZyT8zMzMzMzPTPwAAAAAAAARAmpmZmZmZuT+amZmZmZnJPzMzMzMzM9M/mpmZmZmZBUCamZmZmZm5P5qZmZmZmck/mpmZmZmZuT9VVVVVVVXVPw==
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              2.7184554438
            </Value>
          </InformationKey>
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="binary" RangeMin="0" RangeMax="9">
          WAAAAAAAAAAAAAAAAgAAAAAAAAABAAAAAAAAAAMAAAAAAAAABQAAAAAAAAAEAAAAAAAAAAYAAAAAAAAABwAAAAAAAAAIAAAAAAAAAAkAAAAAAAAACQAAAAAAAAA=
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="binary" RangeMin="6" RangeMax="11">
          GAAAAAYAAAAAAAAACgAAAAAAAAALAAAAAAAAAA==
        </DataArray>
        <DataArray type="UInt8" Name="types" format="binary" RangeMin="1" RangeMax="13">
          AwAAAA0KAQ==
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)VTK"},
{"vtk_binary_zlib_64.vtu", R"VTK(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64" compressor="vtkZLibDataCompressor">
  <UnstructuredGrid>
    <Piece NumberOfPoints="10" NumberOfCells="3">
      <PointData>
        <DataArray type="Float64" Name="temp" NumberOfComponents="3" format="binary" RangeMin="0" RangeMax="33.67491648096547">
          BAAAAAAAAABAAAAAAAAAADAAAAAAAAAAGAAAAAAAAAAhAAAAAAAAACIAAAAAAAAAHAAAAAAAAAA=eF5jYMAHPthDGQ4QisMBlS/gAAA17wJIeF5jYAABCQcwxcABpWF8JSgtAKUVoLQGlBZxAABPTALHeF5jYAABFQcwxaAHpSWgtAaUNoLSMlBaB0qbOgAAXdIDQnheY2AAAQUHMMVgAKUtoLQSlDaC0tYOADXOApg=
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              33.674916481
            </Value>
          </InformationKey>
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Int32" Name="gmsh:physical" format="binary" RangeMin="-6" RangeMax="7">
          AQAAAAAAAABAAAAAAAAAAAwAAAAAAAAAEwAAAAAAAAA=eF5jZWBg+PX//392IA0AGiIEBA==
        </DataArray>
        <DataArray type="Float64" Name="quality" format="binary" RangeMin="0.25" RangeMax="1">
          AQAAAAAAAABAAAAAAAAAABgAAAAAAAAAFQAAAAAAAAA=eF5jYACBB/ZgiuEClP5gDwAgfQNe
        </DataArray>
      </CellData>
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="binary" RangeMin="0" RangeMax="2.7184554438136375">
          BAAAAAAAAABAAAAAAAAAADAAAAAAAAAAEgAAAAAAAAATAAAAAAAAACIAAAAAAAAAIAAAAAAAAAA=eF5jYMAHPtjjlQbKAwAqXgJfeF5jYMAHPtij0ujiDAwAUl0DjnheY2AAgQ/2DFB61kwQ2AmlT9obg8FlqDyLA7o8AIfMF0N4XjM2BoHL9rNmggCrA4TeCeWftIfxQ8Hgqj0AHBUW8A==
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              2.7184554438
            </Value>
          </InformationKey>
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="binary" RangeMin="0" RangeMax="9">
          AgAAAAAAAABAAAAAAAAAABgAAAAAAAAAHgAAAAAAAAAOAAAAAAAAAA==eF5jYIAAJijNCKWZoTQrlGaB0mxQmh1KAwAC8AAdeF7jYIAATjQaAAGwABs=
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="binary" RangeMin="6" RangeMax="11">
          AQAAAAAAAABAAAAAAAAAABgAAAAAAAAAEAAAAAAAAAA=eF5jY4AALijNDaUBAaAAHA==
        </DataArray>
        <DataArray type="UInt8" Name="types" format="binary" RangeMin="1" RangeMax="13">
          AQAAAAAAAABAAAAAAAAAAAMAAAAAAAAACwAAAAAAAAA=eF7j5WIEAAA/ABk=
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)VTK"},
{"vtk_appended_raw_none_64.vtu", std::string(
     "<VTKFile type=\042UnstructuredGrid\042 version=\0421.0\042 byte_order=\042LittleEndian\042 header_typ"
     "e=\042UInt64\042>\012"
     "  <UnstructuredGrid>\012"
     "    <Piece NumberOfPoints=\04210\042                   NumberOfCells=\0423\042                   >\012"
     "      <PointData>\012"
     "        <DataArray type=\042Float64\042 Name=\042temp\042 NumberOfComponents=\0423\042 format=\042app"
     "ended\042 RangeMin=\0420\042                    RangeMax=\04233.674916481\042         offset=\0420\042"
     "                   >\012"
     "          <InformationKey name=\042L2_NORM_RANGE\042 location=\042vtkDataArray\042 length=\0422\042>\012"
     "            <Value index=\0420\042>\012"
     "              0\012"
     "            </Value>\012"
     "            <Value index=\0421\042>\012"
     "              33.674916481\012"
     "            </Value>\012"
     "          </InformationKey>\012"
     "        </DataArray>\012"
     "      </PointData>\012"
     "      <CellData>\012"
     "        <DataArray type=\042Int32\042 Name=\042gmsh:physical\042 format=\042appended\042 RangeMin=\042"
     "-6\042                   RangeMax=\0427\042                    offset=\042248\042                 >\012"
     "        </DataArray>\012"
     "        <DataArray type=\042Float64\042 Name=\042quality\042 format=\042appended\042 RangeMin=\0420.2"
     "5\042                 RangeMax=\0421\042                    offset=\042268\042                 >\012"
     "        </DataArray>\012"
     "      </CellData>\012"
     "      <Points>\012"
     "        <DataArray type=\042Float64\042 Name=\042Points\042 NumberOfComponents=\0423\042 format=\042a"
     "ppended\042 RangeMin=\0420\042                    RangeMax=\0422.7184554438\042         offset=\04230"
     "0\042                 >\012"
     "          <InformationKey name=\042L2_NORM_RANGE\042 location=\042vtkDataArray\042 length=\0422\042>\012"
     "            <Value index=\0420\042>\012"
     "              0\012"
     "            </Value>\012"
     "            <Value index=\0421\042>\012"
     "              2.7184554438\012"
     "            </Value>\012"
     "          </InformationKey>\012"
     "        </DataArray>\012"
     "      </Points>\012"
     "      <Cells>\012"
     "        <DataArray type=\042Int64\042 Name=\042connectivity\042 format=\042appended\042 RangeMin=\042"
     "\042                     RangeMax=\042\042                     offset=\042548\042                 />\012"
     "        <DataArray type=\042Int64\042 Name=\042offsets\042 format=\042appended\042 RangeMin=\042\042 "
     "                    RangeMax=\042\042                     offset=\042644\042                 />\012"
     "        <DataArray type=\042UInt8\042 Name=\042types\042 format=\042appended\042 RangeMin=\042\042   "
     "                  RangeMax=\042\042                     offset=\042676\042                 >\012"
     "        </DataArray>\012"
     "      </Cells>\012"
     "    </Piece>\012"
     "  </UnstructuredGrid>\012"
     "  <AppendedData encoding=\042raw\042>\012"
     "   _\360\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\360\077\000\000\000\000\000\000\000@\000\000\000"
     "\000\000\000\010@\000\000\000\000\000\000\000@\000\000\000\000\000\000\020@\000\000\000\000\000\000\030"
     "@\000\000\000\000\000\000\010@\000\000\000\000\000\000\030@\000\000\000\000\000\000\042@\000\000\000\000"
     "\000\000\020@\000\000\000\000\000\000 @\000\000\000\000\000\000(@\000\000\000\000\000\000\024@\000\000"
     "\000\000\000\000$@\000\000\000\000\000\000.@\000\000\000\000\000\000\030@\000\000\000\000\000\000(@\000"
     "\000\000\000\000\0002@\000\000\000\000\000\000\034@\000\000\000\000\000\000,@\000\000\000\000\000\000"
     "5@\000\000\000\000\000\000 @\000\000\000\000\000\0000@\000\000\000\000\000\0008@\000\000\000\000\000\000"
     "\042@\000\000\000\000\000\0002@\000\000\000\000\000\000;@\014\000\000\000\000\000\000\000\005\000\000"
     "\000\372\377\377\377\007\000\000\000\030\000\000\000\000\000\000\000\000\000\000\000\000\000\340\077\000"
     "\000\000\000\000\000\320\077\000\000\000\000\000\000\360\077\360\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\360\077\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\000\000\000\360\077\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\360\077\000\000\000\000\000\000\360\077\000\000\000"
     "\000\000\000\000\000\000\000\000\000\000\000\360\077\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\360\077\000\000\000\000\000\000\360\077\232\231\231\231\231\231\271\077\232\231\231\231\231\231\311"
     "\077333333\323\077\000\000\000\000\000\000\004@\232\231\231\231\231\231\271\077\232\231\231\231\231\231"
     "\311\077333333\323\077\232\231\231\231\231\231\005@\232\231\231\231\231\231\271\077\232\231\231\231\231"
     "\231\311\077\232\231\231\231\231\231\271\077UUUUUU\325\077X\000\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\002\000\000\000\000\000\000\000\001\000\000\000\000\000\000\000\003\000\000\000\000\000"
     "\000\000\005\000\000\000\000\000\000\000\004\000\000\000\000\000\000\000\006\000\000\000\000\000\000\000"
     "\007\000\000\000\000\000\000\000\010\000\000\000\000\000\000\000\011\000\000\000\000\000\000\000\011\000"
     "\000\000\000\000\000\000\030\000\000\000\000\000\000\000\006\000\000\000\000\000\000\000\012"
     "\000\000\000\000\000\000\000\013\000\000\000\000\000\000\000\003\000\000\000\000\000\000\000\015\012"
     "\001\012"
     "  </AppendedData>\012"
     "</VTKFile>\012"
     "",
     2919)},
{"vtk_appended_raw_zlib_32.vtu", std::string(
     "<VTKFile type=\042UnstructuredGrid\042 version=\0420.1\042 byte_order=\042LittleEndian\042 header_typ"
     "e=\042UInt32\042 compressor=\042vtkZLibDataCompressor\042>\012"
     "  <UnstructuredGrid>\012"
     "    <Piece NumberOfPoints=\04210\042                   NumberOfCells=\0423\042                   >\012"
     "      <PointData>\012"
     "        <DataArray type=\042Float64\042 Name=\042temp\042 NumberOfComponents=\0423\042 format=\042app"
     "ended\042 RangeMin=\0420\042                    RangeMax=\04233.674916481\042         offset=\0420\042"
     "                   >\012"
     "          <InformationKey name=\042L2_NORM_RANGE\042 location=\042vtkDataArray\042 length=\0422\042>\012"
     "            <Value index=\0420\042>\012"
     "              0\012"
     "            </Value>\012"
     "            <Value index=\0421\042>\012"
     "              33.674916481\012"
     "            </Value>\012"
     "          </InformationKey>\012"
     "        </DataArray>\012"
     "      </PointData>\012"
     "      <CellData>\012"
     "        <DataArray type=\042Int32\042 Name=\042gmsh:physical\042 format=\042appended\042 RangeMin=\042"
     "-6\042                   RangeMax=\0427\042                    offset=\042147\042                 >\012"
     "        </DataArray>\012"
     "        <DataArray type=\042Float64\042 Name=\042quality\042 format=\042appended\042 RangeMin=\0420.2"
     "5\042                 RangeMax=\0421\042                    offset=\042182\042                 >\012"
     "        </DataArray>\012"
     "      </CellData>\012"
     "      <Points>\012"
     "        <DataArray type=\042Float64\042 Name=\042Points\042 NumberOfComponents=\0423\042 format=\042a"
     "ppended\042 RangeMin=\0420\042                    RangeMax=\0422.7184554438\042         offset=\04221"
     "9\042                 >\012"
     "          <InformationKey name=\042L2_NORM_RANGE\042 location=\042vtkDataArray\042 length=\0422\042>\012"
     "            <Value index=\0420\042>\012"
     "              0\012"
     "            </Value>\012"
     "            <Value index=\0421\042>\012"
     "              2.7184554438\012"
     "            </Value>\012"
     "          </InformationKey>\012"
     "        </DataArray>\012"
     "      </Points>\012"
     "      <Cells>\012"
     "        <DataArray type=\042Int64\042 Name=\042connectivity\042 format=\042appended\042 RangeMin=\042"
     "\042                     RangeMax=\042\042                     offset=\042350\042                 />\012"
     "        <DataArray type=\042Int64\042 Name=\042offsets\042 format=\042appended\042 RangeMin=\042\042 "
     "                    RangeMax=\042\042                     offset=\042414\042                 />\012"
     "        <DataArray type=\042UInt8\042 Name=\042types\042 format=\042appended\042 RangeMin=\042\042   "
     "                  RangeMax=\042\042                     offset=\042446\042                 >\012"
     "        </DataArray>\012"
     "      </Cells>\012"
     "    </Piece>\012"
     "  </UnstructuredGrid>\012"
     "  <AppendedData encoding=\042raw\042>\012"
     "   _\004\000\000\000@\000\000\0000\000\000\000\030\000\000\000!\000\000\000\042\000\000\000\034\000\000"
     "\000x^c`\300\007>\330C\031\016\020\212\303\001\225/\340\000\0005\357\002Hx^c`\000\001\011\0070\305\300"
     "\001\245a|%(-\000\245\025\240\264\006\224\026q\000\000OL\002\307x^c`\000\001\025\0070\305\240\007\245"
     "%\240\264\006\2246\202\3222PZ\007J\233:\000\000]\322\003Bx^c`\000\001\005\0070\305`\000\245-\240\264\022"
     "\2246\202\322\326\016\0005\316\002\230\001\000\000\000@\000\000\000\014\000\000\000\023\000\000\000x^"
     "ce``\370\365\377\377\177v \015\000\032\042\004\004\001\000\000\000@\000\000\000\030\000\000\000\025\000"
     "\000\000x^c`\000\201\007\366`\212\341\002\224\376`\017\000 }\003^\004\000\000\000@\000\000\0000\000\000"
     "\000\022\000\000\000\023\000\000\000\042\000\000\000 \000\000\000x^c`\300\007>\330\343\225\006\312\003"
     "\000*^\002_x^c`\300\007>\330\243\322\350\342\014\014\000R]\003\216x^c`\000\201\017\366\014Pz\326L\020"
     "\330\011\245O\332\033\203\301e\250<\213\003\272<\000\207\314\027Cx^36\006\201\313\366\263f\202\000\253"
     "\003\204\336\011\345\237\264\207\361C\301\340\252=\000\034\025\026\360\002\000\000\000@\000\000\000\030"
     "\000\000\000\036\000\000\000\016\000\000\000x^c`\200\000&(\315\010\245\231\2414+\224f\201\322lP\232\035"
     "J\003\000\002\360\000\035x^\343`\200\000N4\032\000\001\260\000\033\001\000\000\000@\000\000\000\030\000"
     "\000\000\020\000\000\000x^cc\200\000.(\315\015\245\001\001\240\000\034\001\000\000\000@\000\000\000\003"
     "\000\000\000\013\000\000\000x^\343\345b\004\000\000\077\000\031\012"
     "  </AppendedData>\012"
     "</VTKFile>\012"
     "",
     2740)},
{"vtk_appended_b64_none_32.vtu", R"VTK(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian" header_type="UInt32">
  <UnstructuredGrid>
    <Piece NumberOfPoints="10"                   NumberOfCells="3"                   >
      <PointData>
        <DataArray type="Float64" Name="temp" NumberOfComponents="3" format="appended" RangeMin="0"                    RangeMax="33.674916481"         offset="0"                   >
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              33.674916481
            </Value>
          </InformationKey>
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Int32" Name="gmsh:physical" format="appended" RangeMin="-6"                   RangeMax="7"                    offset="328"                 >
        </DataArray>
        <DataArray type="Float64" Name="quality" format="appended" RangeMin="0.25"                 RangeMax="1"                    offset="352"                 >
        </DataArray>
      </CellData>
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="appended" RangeMin="0"                    RangeMax="2.7184554438"         offset="392"                 >
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              2.7184554438
            </Value>
          </InformationKey>
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="appended" RangeMin=""                     RangeMax=""                     offset="720"                 />
        <DataArray type="Int64" Name="offsets" format="appended" RangeMin=""                     RangeMax=""                     offset="844"                 />
        <DataArray type="UInt8" Name="types" format="appended" RangeMin=""                     RangeMax=""                     offset="884"                 >
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
  <AppendedData encoding="base64">
   _8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAPA/AAAAAAAAAEAAAAAAAAAIQAAAAAAAAABAAAAAAAAAEEAAAAAAAAAYQAAAAAAAAAhAAAAAAAAAGEAAAAAAAAAiQAAAAAAAABBAAAAAAAAAIEAAAAAAAAAoQAAAAAAAABRAAAAAAAAAJEAAAAAAAAAuQAAAAAAAABhAAAAAAAAAKEAAAAAAAAAyQAAAAAAAABxAAAAAAAAALEAAAAAAAAA1QAAAAAAAACBAAAAAAAAAMEAAAAAAAAA4QAAAAAAAACJAAAAAAAAAMkAAAAAAAAA7QA==DAAAAAUAAAD6////BwAAAA==GAAAAAAAAAAAAOA/AAAAAAAA0D8AAAAAAADwPw==8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAPA/AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA8D8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAADwPwAAAAAAAPA/AAAAAAAAAAAAAAAAAADwPwAAAAAAAAAAAAAAAAAA8D8AAAAAAADwP5qZmZmZmbk/mpmZmZmZyT8zMzMzMzPTPwAAAAAAAARAmpmZmZmZuT+amZmZmZnJPzMzMzMzM9M/mpmZmZmZBUCamZmZmZm5P5qZmZmZmck/mpmZmZmZuT9VVVVVVVXVPw==WAAAAAAAAAAAAAAAAgAAAAAAAAABAAAAAAAAAAMAAAAAAAAABQAAAAAAAAAEAAAAAAAAAAYAAAAAAAAABwAAAAAAAAAIAAAAAAAAAAkAAAAAAAAACQAAAAAAAAA=GAAAAAYAAAAAAAAACgAAAAAAAAALAAAAAAAAAA==AwAAAA0KAQ==
  </AppendedData>
</VTKFile>
)VTK"},
{"vtk_appended_b64_zlib_64.vtu", R"VTK(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64" compressor="vtkZLibDataCompressor">
  <UnstructuredGrid>
    <Piece NumberOfPoints="10"                   NumberOfCells="3"                   >
      <PointData>
        <DataArray type="Float64" Name="temp" NumberOfComponents="3" format="appended" RangeMin="0"                    RangeMax="33.674916481"         offset="0"                   >
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              33.674916481
            </Value>
          </InformationKey>
        </DataArray>
      </PointData>
      <CellData>
        <DataArray type="Int32" Name="gmsh:physical" format="appended" RangeMin="-6"                   RangeMax="7"                    offset="236"                 >
        </DataArray>
        <DataArray type="Float64" Name="quality" format="appended" RangeMin="0.25"                 RangeMax="1"                    offset="308"                 >
        </DataArray>
      </CellData>
      <Points>
        <DataArray type="Float64" Name="Points" NumberOfComponents="3" format="appended" RangeMin="0"                    RangeMax="2.7184554438"         offset="380"                 >
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">
              0
            </Value>
            <Value index="1">
              2.7184554438
            </Value>
          </InformationKey>
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="appended" RangeMin=""                     RangeMax=""                     offset="596"                 />
        <DataArray type="Int64" Name="offsets" format="appended" RangeMin=""                     RangeMax=""                     offset="712"                 />
        <DataArray type="UInt8" Name="types" format="appended" RangeMin=""                     RangeMax=""                     offset="780"                 >
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
  <AppendedData encoding="base64">
   _BAAAAAAAAABAAAAAAAAAADAAAAAAAAAAGAAAAAAAAAAhAAAAAAAAACIAAAAAAAAAHAAAAAAAAAA=eF5jYMAHPthDGQ4QisMBlS/gAAA17wJIeF5jYAABCQcwxcABpWF8JSgtAKUVoLQGlBZxAABPTALHeF5jYAABFQcwxaAHpSWgtAaUNoLSMlBaB0qbOgAAXdIDQnheY2AAAQUHMMVgAKUtoLQSlDaC0tYOADXOApg=AQAAAAAAAABAAAAAAAAAAAwAAAAAAAAAEwAAAAAAAAA=eF5jZWBg+PX//392IA0AGiIEBA==AQAAAAAAAABAAAAAAAAAABgAAAAAAAAAFQAAAAAAAAA=eF5jYACBB/ZgiuEClP5gDwAgfQNeBAAAAAAAAABAAAAAAAAAADAAAAAAAAAAEgAAAAAAAAATAAAAAAAAACIAAAAAAAAAIAAAAAAAAAA=eF5jYMAHPtjjlQbKAwAqXgJfeF5jYMAHPtij0ujiDAwAUl0DjnheY2AAgQ/2DFB61kwQ2AmlT9obg8FlqDyLA7o8AIfMF0N4XjM2BoHL9rNmggCrA4TeCeWftIfxQ8Hgqj0AHBUW8A==AgAAAAAAAABAAAAAAAAAABgAAAAAAAAAHgAAAAAAAAAOAAAAAAAAAA==eF5jYIAAJijNCKWZoTQrlGaB0mxQmh1KAwAC8AAdeF7jYIAATjQaAAGwABs=AQAAAAAAAABAAAAAAAAAABgAAAAAAAAAEAAAAAAAAAA=eF5jY4AALijNDaUBAaAAHA==AQAAAAAAAABAAAAAAAAAAAMAAAAAAAAACwAAAAAAAAA=eF7j5WIEAAA/ABk=
  </AppendedData>
</VTKFile>
)VTK"},
{"vtk_legacy42_bin.vtk", std::string(
     "# vtk DataFile Version 4.2\012"
     "vtk output\012"
     "BINARY\012"
     "DATASET UNSTRUCTURED_GRID\012"
     "POINTS 10 double\012"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\077\360"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\077\360\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\000\000\000\000\000\000\077\360\000\000\000\000\000\000\077\360\000\000\000\000\000\000"
     "\000\000\000\000\000\000\000\000\077\360\000\000\000\000\000\000\000\000\000\000\000\000\000\000\077\360"
     "\000\000\000\000\000\000\077\360\000\000\000\000\000\000\077\271\231\231\231\231\231\232\077\311\231\231"
     "\231\231\231\232\077\323333333@\004\000\000\000\000\000\000\077\271\231\231\231\231\231\232\077\311\231"
     "\231\231\231\231\232\077\323333333@\005\231\231\231\231\231\232\077\271\231\231\231\231\231\232\077\311"
     "\231\231\231\231\231\232\077\271\231\231\231\231\231\232\077\325UUUUUU\012"
     "METADATA\012"
     "INFORMATION 1\012"
     "NAME L2_NORM_RANGE LOCATION vtkDataArray\012"
     "DATA 2 0 2.71846 \012"
     "\012"
     "CELLS 3 14\012"
     "\000\000\000\006\000\000\000\000\000\000\000\002\000\000\000\001\000\000\000\003\000\000\000\005\000\000"
     "\000\004\000\000\000\004\000\000\000\006\000\000\000\007\000\000\000\010\000\000\000\011\000\000\000\001"
     "\000\000\000\011\012"
     "CELL_TYPES 3\012"
     "\000\000\000\015\000\000\000\012"
     "\000\000\000\001\012"
     "CELL_DATA 3\012"
     "FIELD FieldData 2\012"
     "gmsh:physical 1 3 int\012"
     "\000\000\000\005\377\377\377\372\000\000\000\007\012"
     "METADATA\012"
     "INFORMATION 0\012"
     "\012"
     "quality 1 3 double\012"
     "\077\340\000\000\000\000\000\000\077\320\000\000\000\000\000\000\077\360\000\000\000\000\000\000\012"
     "METADATA\012"
     "INFORMATION 0\012"
     "\012"
     "POINT_DATA 10\012"
     "FIELD FieldData 1\012"
     "temp 3 10 double\012"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\077\360"
     "\000\000\000\000\000\000@\000\000\000\000\000\000\000@\010\000\000\000\000\000\000@\000\000\000\000\000"
     "\000\000@\020\000\000\000\000\000\000@\030\000\000\000\000\000\000@\010\000\000\000\000\000\000@\030\000"
     "\000\000\000\000\000@\042\000\000\000\000\000\000@\020\000\000\000\000\000\000@ \000\000\000\000\000\000"
     "@(\000\000\000\000\000\000@\024\000\000\000\000\000\000@$\000\000\000\000\000\000@.\000\000\000\000\000"
     "\000@\030\000\000\000\000\000\000@(\000\000\000\000\000\000@2\000\000\000\000\000\000@\034\000\000\000"
     "\000\000\000@,\000\000\000\000\000\000@5\000\000\000\000\000\000@ \000\000\000\000\000\000@0\000\000\000"
     "\000\000\000@8\000\000\000\000\000\000@\042\000\000\000\000\000\000@2\000\000\000\000\000\000@;\000\000"
     "\000\000\000\000\012"
     "METADATA\012"
     "INFORMATION 1\012"
     "NAME L2_NORM_RANGE LOCATION vtkDataArray\012"
     "DATA 2 0 33.6749 \012"
     "\012"
     "",
     1036)},
{"vtk_legacy51_ascii.vtk", R"VTK(# vtk DataFile Version 5.1
vtk output
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 10 double
0 0 0 1 0 0 0 1 0 
0 0 1 1 0 1 0 1 1 
0.1 0.2 0.3 2.5 0.1 0.2 0.3 2.7 0.1 
0.2 0.1 0.33333333333 
METADATA
INFORMATION 1
NAME L2_NORM_RANGE LOCATION vtkDataArray
DATA 2 0 2.71846 

CELLS 4 11
OFFSETS vtktypeint64
0 6 10 11 
CONNECTIVITY vtktypeint64
0 2 1 3 5 4 6 7 8 
9 9 
CELL_TYPES 3
13
10
1

CELL_DATA 3
FIELD FieldData 2
gmsh:physical 1 3 int
5 -6 7 
METADATA
INFORMATION 0

quality 1 3 double
0.5 0.25 1 
METADATA
INFORMATION 0

POINT_DATA 10
FIELD FieldData 1
temp 3 10 double
0 0 0 1 2 3 2 4 6 
3 6 9 4 8 12 5 10 15 
6 12 18 7 14 21 8 16 24 
9 18 27 
METADATA
INFORMATION 1
NAME L2_NORM_RANGE LOCATION vtkDataArray
DATA 2 0 33.6749 

)VTK"},
{"vtk_legacy51_bin.vtk", std::string(
     "# vtk DataFile Version 5.1\012"
     "vtk output\012"
     "BINARY\012"
     "DATASET UNSTRUCTURED_GRID\012"
     "POINTS 10 double\012"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\077\360"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\077\360\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000"
     "\000\000\000\000\000\000\000\000\000\000\077\360\000\000\000\000\000\000\077\360\000\000\000\000\000\000"
     "\000\000\000\000\000\000\000\000\077\360\000\000\000\000\000\000\000\000\000\000\000\000\000\000\077\360"
     "\000\000\000\000\000\000\077\360\000\000\000\000\000\000\077\271\231\231\231\231\231\232\077\311\231\231"
     "\231\231\231\232\077\323333333@\004\000\000\000\000\000\000\077\271\231\231\231\231\231\232\077\311\231"
     "\231\231\231\231\232\077\323333333@\005\231\231\231\231\231\232\077\271\231\231\231\231\231\232\077\311"
     "\231\231\231\231\231\232\077\271\231\231\231\231\231\232\077\325UUUUUU\012"
     "METADATA\012"
     "INFORMATION 1\012"
     "NAME L2_NORM_RANGE LOCATION vtkDataArray\012"
     "DATA 2 0 2.71846 \012"
     "\012"
     "CELLS 4 11\012"
     "OFFSETS vtktypeint64\012"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\006\000\000\000\000\000\000\000\012"
     "\000\000\000\000\000\000\000\013\012"
     "CONNECTIVITY vtktypeint64\012"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\002\000\000\000\000\000\000\000\001\000\000"
     "\000\000\000\000\000\003\000\000\000\000\000\000\000\005\000\000\000\000\000\000\000\004\000\000\000\000"
     "\000\000\000\006\000\000\000\000\000\000\000\007\000\000\000\000\000\000\000\010\000\000\000\000\000\000"
     "\000\011\000\000\000\000\000\000\000\011\012"
     "CELL_TYPES 3\012"
     "\000\000\000\015\000\000\000\012"
     "\000\000\000\001\012"
     "CELL_DATA 3\012"
     "FIELD FieldData 2\012"
     "gmsh:physical 1 3 int\012"
     "\000\000\000\005\377\377\377\372\000\000\000\007\012"
     "METADATA\012"
     "INFORMATION 0\012"
     "\012"
     "quality 1 3 double\012"
     "\077\340\000\000\000\000\000\000\077\320\000\000\000\000\000\000\077\360\000\000\000\000\000\000\012"
     "METADATA\012"
     "INFORMATION 0\012"
     "\012"
     "POINT_DATA 10\012"
     "FIELD FieldData 1\012"
     "temp 3 10 double\012"
     "\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\000\077\360"
     "\000\000\000\000\000\000@\000\000\000\000\000\000\000@\010\000\000\000\000\000\000@\000\000\000\000\000"
     "\000\000@\020\000\000\000\000\000\000@\030\000\000\000\000\000\000@\010\000\000\000\000\000\000@\030\000"
     "\000\000\000\000\000@\042\000\000\000\000\000\000@\020\000\000\000\000\000\000@ \000\000\000\000\000\000"
     "@(\000\000\000\000\000\000@\024\000\000\000\000\000\000@$\000\000\000\000\000\000@.\000\000\000\000\000"
     "\000@\030\000\000\000\000\000\000@(\000\000\000\000\000\000@2\000\000\000\000\000\000@\034\000\000\000"
     "\000\000\000@,\000\000\000\000\000\000@5\000\000\000\000\000\000@ \000\000\000\000\000\000@0\000\000\000"
     "\000\000\000@8\000\000\000\000\000\000@\042\000\000\000\000\000\000@2\000\000\000\000\000\000@;\000\000"
     "\000\000\000\000\012"
     "METADATA\012"
     "INFORMATION 1\012"
     "NAME L2_NORM_RANGE LOCATION vtkDataArray\012"
     "DATA 2 0 33.6749 \012"
     "\012"
     "",
     1148)},
};
// clang-format on

TEST(Vtu, ReadsFilesWrittenByVtk) {
  const std::vector<std::array<double, 3>> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
                                                     {0, 1, 1}, {0.1, 0.2, 0.3}, {2.5, 0.1, 0.2},
                                                     {0.3, 2.7, 0.1}, {0.2, 0.1, 1.0 / 3}};
  ASSERT_EQ(std::size(kVtkWritten), 10u);
  for (const Fixture& f : kVtkWritten) {
    SCOPED_TRACE(f.name);
    const std::string name = f.name;
    const MeshArrays m = name.ends_with(".vtu") ? io::parse_vtu(f.content, name) : io::parse_vtk(f.content, name);
    ASSERT_EQ(m.num_points(), points.size());
    // VTK's legacy ASCII writer prints 11 significant digits; everything else is exact.
    const bool exact = name != "vtk_legacy51_ascii.vtk";
    for (std::size_t i = 0; i < points.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        if (exact) EXPECT_EQ(m.points[i][k], points[i][k]) << "point " << i;
        else EXPECT_NEAR(m.points[i][k], points[i][k], 1e-10);
      }
    ASSERT_EQ(m.cell_types, (std::vector<CellType>{CellType::prism, CellType::tetrahedron}));
    EXPECT_EQ(std::vector<index_t>(m.cell(0).begin(), m.cell(0).end()), (std::vector<index_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(std::vector<index_t>(m.cell(1).begin(), m.cell(1).end()), (std::vector<index_t>{6, 7, 8, 9}));
    EXPECT_GT(signed_volume(m, 0), 0);
    EXPECT_GT(signed_volume(m, 1), 0);
    ASSERT_EQ(m.cell_data.size(), 1u);
    EXPECT_EQ(m.cell_data.at("gmsh:physical"), (std::vector<std::int64_t>{5, -6}));
  }
}

}  // namespace
}  // namespace nhmd::test
