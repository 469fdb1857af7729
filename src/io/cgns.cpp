// CGNS (.cgns): read and written through Debian's libcgns 3.4 (HDF5 or ADF files).
//
// Read: every zone of the first base, one after the other (zones are not merged: a node on a
// zone interface appears once per zone). Unstructured zones: sections of the seven linear types
// (BAR_2, TRI_3, QUAD_4, TETRA_4, PYRA_5, PENTA_6, HEXA_8) and MIXED sections of them, the
// cells in element-id order; CGNS's linear node orders are nhmd's (Gmsh's) (pinned by
// tests/io/cgns_test.cpp through cgns_to_vtk, CGNS's own converter); NODE sections skipped;
// higher-order and polyhedral (NGON_n, NFACE_n) sections refused, naming the section.
// Structured zones: read as hexes (3D) or quads (2D), i varying fastest. Boundary conditions:
// a BC on faces (PointList/PointRange at FaceCenter/EdgeCenter, or ElementList/ElementRange) as
// integer cell data "cgns:bc:<name>" (its BCType_t value on the member cells, 0 elsewhere); a BC
// on vertices as a point array "cgns:bc:<name>" (the BCType_t value on members, 0 elsewhere).
// Cell data "cgns:zone" holds each cell's zone (1-based). Flow solutions: Vertex fields as
// point arrays, CellCenter fields as cell arrays of the zone's cells of its cell dimension (NaN
// on the others). Not kept: other bases, families, zone connectivity, BC data sets, reference
// states, other grid locations.
// Write: one base, one unstructured zone; the cells of the mesh's top dimension first, in their
// order (their element ids 1..n, which CellCenter fields need; one section, MIXED where they have
// several types), then one section per lower-dimension type; the BCs back from
// "cgns:bc:<name>" arrays (faces as PointList at FaceCenter, or EdgeCenter for a 2D mesh;
// vertices as PointList at Vertex); point arrays (a k-component one as name_0..) as a Vertex
// solution; cell arrays and other integer cell data, on the top-dimension cells, as a
// CellCenter solution (names of at most 32 characters). Written under a temporary name beside
// the path and renamed, so a failed write leaves nothing.
#include <cgnslib.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::io {
namespace {

constexpr const char* kBc = "cgns:bc:";
constexpr const char* kZone = "cgns:zone";
constexpr cgsize_t kMaxCount = std::numeric_limits<cgsize_t>::max() / 8;

struct CgFile {
  int fn = -1;
  ~CgFile() {
    if (fn >= 0) cg_close(fn);
  }
};

void check(int rc, const std::string& path, const std::string& what) {
  if (rc != CG_OK) throw InputError(fmt::format("{}: cannot read {} ({})", path, what, cg_get_error()));
}
void put(int rc, const std::string& path, const std::string& what) {
  if (rc != CG_OK) throw InputError(fmt::format("{}: cannot write {} ({})", path, what, cg_get_error()));
}

bool cgns_linear(CGNS_ENUMT(ElementType_t) t, CellType& out) {
  switch (t) {
    case CGNS_ENUMV(BAR_2): out = CellType::line; return true;
    case CGNS_ENUMV(TRI_3): out = CellType::triangle; return true;
    case CGNS_ENUMV(QUAD_4): out = CellType::quadrilateral; return true;
    case CGNS_ENUMV(TETRA_4): out = CellType::tetrahedron; return true;
    case CGNS_ENUMV(PYRA_5): out = CellType::pyramid; return true;
    case CGNS_ENUMV(PENTA_6): out = CellType::prism; return true;
    case CGNS_ENUMV(HEXA_8): out = CellType::hexahedron; return true;
    default: return false;
  }
}
CGNS_ENUMT(ElementType_t) cgns_type(CellType t) {
  switch (t) {
    case CellType::line: return CGNS_ENUMV(BAR_2);
    case CellType::triangle: return CGNS_ENUMV(TRI_3);
    case CellType::quadrilateral: return CGNS_ENUMV(QUAD_4);
    case CellType::tetrahedron: return CGNS_ENUMV(TETRA_4);
    case CellType::pyramid: return CGNS_ENUMV(PYRA_5);
    case CellType::prism: return CGNS_ENUMV(PENTA_6);
    case CellType::hexahedron: return CGNS_ENUMV(HEXA_8);
  }
  return CGNS_ENUMV(ElementTypeNull);
}

std::string type_name(CGNS_ENUMT(ElementType_t) t) {
  const char* n = (t >= 0 && t < NofValidElementTypes) ? ElementTypeName[t] : nullptr;
  return n ? n : fmt::format("type {}", static_cast<int>(t));
}

// One zone: its cells appended to m, their element ids, and the map element id -> cell.
struct ZoneCells {
  std::map<cgsize_t, std::size_t> cell_of_element;
  std::vector<std::size_t> top_cells;  // cells of the zone's cell dimension, by element id
};

void read_unstructured(int fn, int B, int Z, int cell_dim, const std::string& path, const std::string& where,
                       std::size_t base, cgsize_t nverts, cgsize_t file_size, MeshArrays& m, ZoneCells& zc) {
  int nsec = 0;
  check(cg_nsections(fn, B, Z, &nsec), path, where + "sections");
  std::vector<std::pair<cgsize_t, std::vector<index_t>>> cells_by_id;  // element id -> nodes
  std::vector<std::pair<cgsize_t, CellType>> types_by_id;
  for (int S = 1; S <= nsec; ++S) {
    char name[33] = {0};
    CGNS_ENUMT(ElementType_t) type{};
    cgsize_t start = 0, end = 0;
    int nbndry = 0, parent = 0;
    check(cg_section_read(fn, B, Z, S, name, &type, &start, &end, &nbndry, &parent), path,
          fmt::format("{}section {}", where, S));
    const std::string at = fmt::format("{}: {}section '{}': ", path, where, name);
    if (end < start || end - start >= kMaxCount) throw InputError(at + fmt::format("element range {}..{}", start, end));
    if (type == CGNS_ENUMV(NODE)) continue;
    CellType ct{};
    const bool mixed = type == CGNS_ENUMV(MIXED);
    if (!mixed && !cgns_linear(type, ct))
      throw InputError(at + fmt::format("{} elements are not read (nhmd holds the seven linear types: BAR_2, TRI_3, "
                                        "QUAD_4, TETRA_4, PYRA_5, PENTA_6, HEXA_8, and MIXED sections of them)",
                                        type_name(type)));
    cgsize_t size = 0;
    check(cg_ElementDataSize(fn, B, Z, S, &size), path, where + "section " + name);
    const cgsize_t count = end - start + 1;
    if (size < 0 || size > kMaxCount || (!mixed && size != count * num_nodes(ct)))
      throw InputError(at + fmt::format("{} connectivity entries for {} elements", size, count));
    if (size > file_size || count > file_size)
      throw InputError(at + fmt::format("{} connectivity entries, more than the file's {} bytes can hold", size,
                                        file_size));
    std::vector<cgsize_t> conn(static_cast<std::size_t>(size));
    if (size > 0 && mixed) {
      // CGNS 3.4 stores MIXED with an ElementStartOffset array (each element: its type, its nodes).
      std::vector<cgsize_t> offsets(static_cast<std::size_t>(count) + 1);
      check(cg_poly_elements_read(fn, B, Z, S, conn.data(), offsets.data(), nullptr), path, at + "connectivity");
    } else if (size > 0) {
      check(cg_elements_read(fn, B, Z, S, conn.data(), nullptr), path, at + "connectivity");
    }
    std::size_t k = 0;
    for (cgsize_t e = start; e <= end; ++e) {
      CellType t = ct;
      if (mixed) {
        if (k >= conn.size()) throw InputError(at + fmt::format("element {}: the MIXED connectivity ends", e));
        const auto et = static_cast<CGNS_ENUMT(ElementType_t)>(conn[k++]);
        if (!cgns_linear(et, t))
          throw InputError(at + fmt::format("element {}: {} in a MIXED section is not read", e, type_name(et)));
      }
      const int npe = num_nodes(t);
      if (k + static_cast<std::size_t>(npe) > conn.size())
        throw InputError(at + fmt::format("element {}: the connectivity ends", e));
      std::vector<index_t> nodes(static_cast<std::size_t>(npe));
      for (int i = 0; i < npe; ++i) {
        const cgsize_t v = conn[k++];
        if (v < 1 || v > nverts)
          throw InputError(at + fmt::format("element {}: node {} is out of range 1..{}", e, v, nverts));
        nodes[static_cast<std::size_t>(i)] = static_cast<index_t>(base + static_cast<std::size_t>(v - 1));
      }
      cells_by_id.push_back({e, std::move(nodes)});
      types_by_id.push_back({e, t});
    }
  }
  // Element-id order: sections may come in any order.
  std::vector<std::size_t> order(cells_by_id.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cells_by_id[a].first < cells_by_id[b].first; });
  for (std::size_t i : order) {
    const cgsize_t e = cells_by_id[i].first;
    if (!zc.cell_of_element.emplace(e, m.num_cells()).second)
      throw InputError(fmt::format("{}: {}element {} is in two sections", path, where, e));
    if (descriptor(types_by_id[i].second).dimension == cell_dim) zc.top_cells.push_back(m.num_cells());
    m.add_cell(types_by_id[i].second, cells_by_id[i].second);
  }
}

void read_structured(int cell_dim, const cgsize_t* size, std::size_t base, MeshArrays& m, ZoneCells& zc) {
  const cgsize_t ni = size[0], nj = cell_dim >= 2 ? size[1] : 1, nk = cell_dim >= 3 ? size[2] : 1;
  auto at = [&](cgsize_t i, cgsize_t j, cgsize_t k) {
    return static_cast<index_t>(base + static_cast<std::size_t>(i + ni * (j + nj * k)));
  };
  cgsize_t e = 1;
  if (cell_dim == 3) {
    for (cgsize_t k = 0; k + 1 < nk; ++k)
      for (cgsize_t j = 0; j + 1 < nj; ++j)
        for (cgsize_t i = 0; i + 1 < ni; ++i) {
          zc.cell_of_element[e++] = m.num_cells();
          zc.top_cells.push_back(m.num_cells());
          m.add_cell(CellType::hexahedron, {at(i, j, k), at(i + 1, j, k), at(i + 1, j + 1, k), at(i, j + 1, k),
                                            at(i, j, k + 1), at(i + 1, j, k + 1), at(i + 1, j + 1, k + 1),
                                            at(i, j + 1, k + 1)});
        }
  } else if (cell_dim == 2) {
    for (cgsize_t j = 0; j + 1 < nj; ++j)
      for (cgsize_t i = 0; i + 1 < ni; ++i) {
        zc.cell_of_element[e++] = m.num_cells();
        zc.top_cells.push_back(m.num_cells());
        m.add_cell(CellType::quadrilateral, {at(i, j, 0), at(i + 1, j, 0), at(i + 1, j + 1, 0), at(i, j + 1, 0)});
      }
  }
}

}  // namespace

MeshArrays read_cgns(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("{}: cannot open (no such file)", path));
  std::error_code ec;
  const auto file_size = static_cast<cgsize_t>(std::min<std::uintmax_t>(std::filesystem::file_size(path, ec),
                                                                          static_cast<std::uintmax_t>(kMaxCount)));
  // A declared count (vertices, connectivity entries, BC points) must fit in the file at one
  // byte per entry (HDF5 may compress) before anything is allocated for it.
  auto fits = [&](cgsize_t n, const std::string& what) {
    if (n > file_size)
      throw InputError(fmt::format("{}: {} declares {} entries, more than the file's {} bytes can hold", path, what, n,
                                   file_size));
  };
  int file_type = 0;
  if (cg_is_cgns(path.c_str(), &file_type) != CG_OK)
    throw InputError(fmt::format("{}: not a CGNS file (neither HDF5 nor ADF)", path));
  CgFile f;
  if (cg_open(path.c_str(), CG_MODE_READ, &f.fn) != CG_OK) {
    f.fn = -1;
    throw InputError(fmt::format("{}: not a CGNS file ({})", path, cg_get_error()));
  }
  int nbases = 0;
  check(cg_nbases(f.fn, &nbases), path, "the bases");
  if (nbases < 1) throw InputError(fmt::format("{}: the file has no base", path));
  char bname[33] = {0};
  int cell_dim = 0, phys_dim = 0;
  check(cg_base_read(f.fn, 1, bname, &cell_dim, &phys_dim), path, "base 1");
  if (cell_dim < 1 || cell_dim > 3 || phys_dim < 1 || phys_dim > 3)
    throw InputError(fmt::format("{}: base '{}' has cell dimension {} and physical dimension {}", path, bname,
                                 cell_dim, phys_dim));
  int nzones = 0;
  check(cg_nzones(f.fn, 1, &nzones), path, "the zones");
  MeshArrays m;
  std::vector<std::int64_t> zone_of, element_ids, vertex_ids;
  std::map<std::string, std::vector<std::int64_t>> bc_cells;
  std::map<std::string, DataArray> bc_points;
  std::map<std::string, DataArray> cell_arrays;  // over all cells so far
  for (int Z = 1; Z <= nzones; ++Z) {
    char zname[33] = {0};
    cgsize_t size[9] = {0};
    CGNS_ENUMT(ZoneType_t) zt{};
    check(cg_zone_type(f.fn, 1, Z, &zt), path, fmt::format("zone {}", Z));
    check(cg_zone_read(f.fn, 1, Z, zname, size), path, fmt::format("zone {}", Z));
    const std::string where = fmt::format("zone '{}': ", zname);
    const bool structured = zt == CGNS_ENUMV(Structured);
    if (!structured && zt != CGNS_ENUMV(Unstructured))
      throw InputError(fmt::format("{}: {}unknown zone type", path, where));
    cgsize_t nverts = size[0];
    if (structured) {
      nverts = 1;
      for (int d = 0; d < cell_dim; ++d) {
        if (size[d] < 1 || size[d] > kMaxCount) throw InputError(fmt::format("{}: {}vertex count {}", path, where, size[d]));
        nverts *= size[d];
        if (nverts > kMaxCount) throw InputError(fmt::format("{}: {}too many vertices", path, where));
      }
    } else if (nverts < 0 || nverts > kMaxCount) {
      throw InputError(fmt::format("{}: {}vertex count {}", path, where, nverts));
    }
    fits(nverts, where + "the vertex count");
    const std::size_t base = m.num_points();
    if (base + static_cast<std::size_t>(nverts) >= invalid_index)
      throw InputError(fmt::format("{}: {}too many nodes for this build's indices", path, where));
    {
      cgsize_t lo[3] = {1, 1, 1}, hi[3] = {nverts, 1, 1};
      if (structured)
        for (int d = 0; d < cell_dim; ++d) hi[d] = size[d];
      std::vector<double> xyz[3];
      const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
      for (int d = 0; d < 3; ++d) {
        xyz[d].assign(static_cast<std::size_t>(nverts), 0.0);
        if (d >= phys_dim || nverts == 0) continue;
        check(cg_coord_read(f.fn, 1, Z, names[d], CGNS_ENUMV(RealDouble), lo, hi, xyz[d].data()), path,
              where + names[d]);
      }
      for (std::size_t i = 0; i < static_cast<std::size_t>(nverts); ++i) {
        if (!std::isfinite(xyz[0][i]) || !std::isfinite(xyz[1][i]) || !std::isfinite(xyz[2][i]))
          throw InputError(fmt::format("{}: {}vertex {} has a coordinate that is not finite", path, where, i + 1));
        m.points.push_back({xyz[0][i], xyz[1][i], xyz[2][i]});
      }
    }
    ZoneCells zc;
    if (structured)
      read_structured(cell_dim, size, base, m, zc);
    else
      read_unstructured(f.fn, 1, Z, cell_dim, path, where, base, nverts, file_size, m, zc);
    zone_of.resize(m.num_cells(), Z);
    for (std::size_t i = 0; i < static_cast<std::size_t>(nverts); ++i) vertex_ids.push_back(static_cast<std::int64_t>(i) + 1);
    element_ids.resize(m.num_cells(), 0);
    for (const auto& [e, c] : zc.cell_of_element) element_ids[c] = e;
    for (auto& [k, v] : bc_cells) v.resize(m.num_cells(), 0);
    for (auto& [k, a] : bc_points) a.values.resize(m.num_points(), 0.0);
    for (auto& [k, a] : cell_arrays) a.values.resize(m.num_cells(), std::numeric_limits<double>::quiet_NaN());

    // Boundary conditions (unstructured zones).
    int nbc = 0;
    if (!structured) check(cg_nbocos(f.fn, 1, Z, &nbc), path, where + "boundary conditions");
    for (int BC = 1; BC <= nbc; ++BC) {
      char name[33] = {0};
      CGNS_ENUMT(BCType_t) bctype{};
      CGNS_ENUMT(PointSetType_t) ptset{};
      cgsize_t npnts = 0, normal_size = 0;
      int normal_index[3] = {0, 0, 0}, ndataset = 0;
      CGNS_ENUMT(DataType_t) normal_type{};
      check(cg_boco_info(f.fn, 1, Z, BC, name, &bctype, &ptset, &npnts, normal_index, &normal_size, &normal_type,
                         &ndataset),
            path, fmt::format("{}boundary condition {}", where, BC));
      const std::string at = fmt::format("{}: {}boundary condition '{}': ", path, where, name);
      if (npnts < 0 || npnts > kMaxCount) throw InputError(at + fmt::format("{} points", npnts));
      fits(npnts, at + "its point count");
      CGNS_ENUMT(GridLocation_t) loc = CGNS_ENUMV(Vertex);
      check(cg_boco_gridlocation_read(f.fn, 1, Z, BC, &loc), path, at + "grid location");
      std::vector<cgsize_t> pts(static_cast<std::size_t>(npnts));
      if (npnts > 0) check(cg_boco_read(f.fn, 1, Z, BC, pts.data(), nullptr), path, at + "points");
      std::vector<cgsize_t> ids;
      const bool range = ptset == CGNS_ENUMV(PointRange) || ptset == CGNS_ENUMV(ElementRange);
      if (range) {
        if (npnts != 2) throw InputError(at + "a range needs 2 points");
        if (pts[1] < pts[0] || pts[1] - pts[0] > kMaxCount) throw InputError(at + "an empty or huge range");
        for (cgsize_t e = pts[0]; e <= pts[1]; ++e) ids.push_back(e);
      } else if (ptset == CGNS_ENUMV(PointList) || ptset == CGNS_ENUMV(ElementList)) {
        ids = pts;
      } else {
        throw InputError(at + "point set type is not a list or a range");
      }
      const bool on_elements = ptset == CGNS_ENUMV(ElementRange) || ptset == CGNS_ENUMV(ElementList) ||
                               loc == CGNS_ENUMV(FaceCenter) || loc == CGNS_ENUMV(EdgeCenter) ||
                               loc == CGNS_ENUMV(CellCenter);
      const std::string key = std::string(kBc) + name;
      const auto value = static_cast<std::int64_t>(bctype);
      if (on_elements) {
        auto& v = bc_cells[key];
        v.resize(m.num_cells(), 0);
        for (cgsize_t e : ids) {
          auto it = zc.cell_of_element.find(e);
          if (it == zc.cell_of_element.end()) throw InputError(at + fmt::format("element {} is not in the zone", e));
          v[it->second] = value;
        }
      } else {
        auto& a = bc_points[key];
        a.values.resize(m.num_points(), 0.0);
        for (cgsize_t v : ids) {
          if (v < 1 || v > nverts) throw InputError(at + fmt::format("vertex {} is out of range 1..{}", v, nverts));
          a.values[base + static_cast<std::size_t>(v - 1)] = static_cast<double>(value);
        }
      }
    }

    // Flow solutions.
    int nsols = 0;
    check(cg_nsols(f.fn, 1, Z, &nsols), path, where + "flow solutions");
    for (int S = 1; S <= nsols; ++S) {
      char sname[33] = {0};
      CGNS_ENUMT(GridLocation_t) loc{};
      check(cg_sol_info(f.fn, 1, Z, S, sname, &loc), path, fmt::format("{}flow solution {}", where, S));
      const bool vertex = loc == CGNS_ENUMV(Vertex), center = loc == CGNS_ENUMV(CellCenter);
      if (!vertex && !center) continue;
      if (structured) continue;  // rind and index ranges of structured solutions are not read
      int nfields = 0;
      check(cg_nfields(f.fn, 1, Z, S, &nfields), path, where + sname);
      const cgsize_t n = vertex ? nverts : static_cast<cgsize_t>(zc.top_cells.size());
      for (int F = 1; F <= nfields; ++F) {
        CGNS_ENUMT(DataType_t) dt{};
        char fname[33] = {0};
        check(cg_field_info(f.fn, 1, Z, S, F, &dt, fname), path, fmt::format("{}{} field {}", where, sname, F));
        std::vector<double> v(static_cast<std::size_t>(n));
        cgsize_t lo = 1, hi = n;
        if (n > 0)
          check(cg_field_read(f.fn, 1, Z, S, fname, CGNS_ENUMV(RealDouble), &lo, &hi, v.data()), path,
                fmt::format("{}{} field '{}'", where, sname, fname));
        if (vertex) {
          DataArray& a = m.point_data[fname];
          a.values.resize(base, std::numeric_limits<double>::quiet_NaN());
          a.values.insert(a.values.end(), v.begin(), v.end());
        } else {
          DataArray& a = cell_arrays[fname];
          a.values.resize(m.num_cells(), std::numeric_limits<double>::quiet_NaN());
          for (std::size_t i = 0; i < zc.top_cells.size(); ++i) a.values[zc.top_cells[i]] = v[i];
        }
      }
    }
    for (auto& [k, a] : m.point_data) a.values.resize(m.num_points(), std::numeric_limits<double>::quiet_NaN());
  }
  // The file's numbering (mesh/file_ids.hpp): each zone's element ids and 1-based vertex ids
  // (a second zone starts again at 1; the zone is cell data cgns:zone).
  m.file_ids.format = "CGNS";
  m.file_ids.cells = Numbering::from_ids("element", std::move(element_ids));
  m.file_ids.nodes = Numbering::from_ids("vertex", std::move(vertex_ids));
  m.file_ids.cells_are = "CGNS element ids (per zone)";
  m.file_ids.nodes_are = "CGNS 1-based vertex indices (per zone)";
  m.cell_data[kZone] = std::move(zone_of);
  for (auto& [k, v] : bc_cells) m.cell_data[k] = std::move(v);
  for (auto& [k, a] : bc_points) m.point_data[k] = std::move(a);
  for (auto& [k, a] : cell_arrays) {
    bool integral = true;
    for (double x : a.values) integral = integral && std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 9e15;
    if (integral) {
      std::vector<std::int64_t> iv(a.values.begin(), a.values.end());
      m.cell_data[k] = std::move(iv);
    } else {
      m.cell_fields[k] = std::move(a);
    }
  }
  return m;
}

namespace {

void write_cgns_to(const std::string& tmp, const std::string& path, const MeshArrays& m) {
  const int dim = std::max(1, m.dimension());
  // Sections: the cells of the top dimension first, in their order (one section of their type,
  // or one MIXED section where they have several types), so that an insertion's output keeps its
  // tool cells first; then one section per lower-dimension type, each in its order.
  std::vector<std::size_t> element_of(m.num_cells());  // 1-based
  std::vector<std::size_t> top;                         // cells of dimension dim, element order
  struct Section {
    bool mixed;
    CellType type;
    std::vector<std::size_t> cells;
  };
  std::vector<Section> sections;
  std::size_t next = 1;
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (descriptor(m.cell_types[c]).dimension == dim) top.push_back(c);
  if (!top.empty()) {
    bool one_type = true;
    for (std::size_t c : top) one_type = one_type && m.cell_types[c] == m.cell_types[top.front()];
    sections.push_back({!one_type, m.cell_types[top.front()], top});
  }
  for (CellType t : all_cell_types) {
    if (descriptor(t).dimension == dim) continue;
    std::vector<std::size_t> cells;
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      if (m.cell_types[c] == t) cells.push_back(c);
    if (!cells.empty()) sections.push_back({false, t, std::move(cells)});
  }
  for (const Section& sec : sections)
    for (std::size_t c : sec.cells) element_of[c] = next++;
  if (m.num_points() >= static_cast<std::size_t>(kMaxCount) || m.num_cells() >= static_cast<std::size_t>(kMaxCount))
    throw UsageError(fmt::format("{}: too large for CGNS's 32-bit sizes in this build", path));
  auto check_name = [&](const std::string& name) {
    if (name.size() > 32)
      throw UsageError(fmt::format("{}: array name '{}' is longer than CGNS's 32 characters", path, name));
  };
  CgFile f;
  if (cg_open(tmp.c_str(), CG_MODE_WRITE, &f.fn) != CG_OK) {
    f.fn = -1;
    throw InputError(fmt::format("{}: cannot create the file ({})", path, cg_get_error()));
  }
  int B = 0, Z = 0;
  put(cg_base_write(f.fn, "Base", dim, 3, &B), path, "the base");
  cgsize_t size[3] = {static_cast<cgsize_t>(m.num_points()), static_cast<cgsize_t>(top.size()), 0};
  put(cg_zone_write(f.fn, B, "Zone", size, CGNS_ENUMV(Unstructured), &Z), path, "the zone");
  const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int d = 0; d < 3; ++d) {
    std::vector<double> v;
    v.reserve(m.num_points());
    for (const auto& p : m.points) v.push_back(p[static_cast<std::size_t>(d)]);
    int C = 0;
    put(cg_coord_write(f.fn, B, Z, CGNS_ENUMV(RealDouble), names[d], v.data(), &C), path, names[d]);
  }
  for (const Section& sec : sections) {
    std::vector<cgsize_t> conn, offsets{0};
    for (std::size_t c : sec.cells) {
      if (sec.mixed) conn.push_back(static_cast<cgsize_t>(cgns_type(m.cell_types[c])));
      for (index_t v : m.cell(c)) conn.push_back(static_cast<cgsize_t>(v) + 1);
      offsets.push_back(static_cast<cgsize_t>(conn.size()));
    }
    int S = 0;
    const auto first = static_cast<cgsize_t>(element_of[sec.cells.front()]);
    const auto last = static_cast<cgsize_t>(element_of[sec.cells.back()]);
    const std::string sname = sec.mixed ? std::string("Cells") : std::string(name(sec.type));
    if (sec.mixed)  // CGNS 3.4: MIXED with its ElementStartOffset array
      put(cg_poly_section_write(f.fn, B, Z, sname.c_str(), CGNS_ENUMV(MIXED), first, last, 0, conn.data(),
                                offsets.data(), &S),
          path, fmt::format("the {} section", sname));
    else
      put(cg_section_write(f.fn, B, Z, sname.c_str(), cgns_type(sec.type), first, last, 0, conn.data(), &S), path,
          fmt::format("the {} section", sname));
  }
  for (const auto& [key, v] : m.cell_data) {
    if (key.rfind(kBc, 0) != 0) continue;
    const std::string bc = key.substr(std::char_traits<char>::length(kBc));
    check_name(bc);
    std::vector<cgsize_t> ids;
    std::int64_t type = CGNS_ENUMV(BCTypeUserDefined);
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      if (v[c] != 0) {
        ids.push_back(static_cast<cgsize_t>(element_of[c]));
        type = v[c];
      }
    std::sort(ids.begin(), ids.end());
    int BC = 0;
    put(cg_boco_write(f.fn, B, Z, bc.c_str(), static_cast<CGNS_ENUMT(BCType_t)>(type), CGNS_ENUMV(PointList),
                      static_cast<cgsize_t>(ids.size()), ids.data(), &BC),
        path, fmt::format("boundary condition '{}'", bc));
    put(cg_boco_gridlocation_write(f.fn, B, Z, BC, dim == 3 ? CGNS_ENUMV(FaceCenter) : CGNS_ENUMV(EdgeCenter)), path,
        fmt::format("boundary condition '{}'", bc));
  }
  for (const auto& [key, a] : m.point_data) {
    if (key.rfind(kBc, 0) != 0 || a.components != 1) continue;
    const std::string bc = key.substr(std::char_traits<char>::length(kBc));
    check_name(bc);
    std::vector<cgsize_t> ids;
    std::int64_t type = CGNS_ENUMV(BCTypeUserDefined);
    for (std::size_t i = 0; i < m.num_points(); ++i)
      if (a.values[i] != 0.0) {
        ids.push_back(static_cast<cgsize_t>(i) + 1);
        type = static_cast<std::int64_t>(a.values[i]);
      }
    int BC = 0;
    put(cg_boco_write(f.fn, B, Z, bc.c_str(), static_cast<CGNS_ENUMT(BCType_t)>(type), CGNS_ENUMV(PointList),
                      static_cast<cgsize_t>(ids.size()), ids.data(), &BC),
        path, fmt::format("boundary condition '{}'", bc));
  }
  // Solutions.
  std::vector<std::pair<std::string, std::vector<double>>> vertex, center;
  for (const auto& [key, a] : m.point_data) {
    if (key.rfind(kBc, 0) == 0 && a.components == 1) continue;
    for (int k = 0; k < a.components; ++k) {
      std::vector<double> v(m.num_points());
      for (std::size_t i = 0; i < v.size(); ++i)
        v[i] = a.values[i * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(k)];
      vertex.push_back({a.components == 1 ? key : fmt::format("{}_{}", key, k), std::move(v)});
    }
  }
  for (const auto& [key, v] : m.cell_data) {
    if (key.rfind(kBc, 0) == 0 || key == kZone) continue;
    std::vector<double> out;
    for (std::size_t c : top) out.push_back(static_cast<double>(v[c]));
    center.push_back({key, std::move(out)});
  }
  for (const auto& [key, a] : m.cell_fields)
    for (int k = 0; k < a.components; ++k) {
      std::vector<double> out;
      for (std::size_t c : top) out.push_back(a.values[c * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(k)]);
      center.push_back({a.components == 1 ? key : fmt::format("{}_{}", key, k), std::move(out)});
    }
  auto write_solution = [&](const char* sname, CGNS_ENUMT(GridLocation_t) loc,
                            const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
    if (fields.empty()) return;
    int S = 0;
    put(cg_sol_write(f.fn, B, Z, sname, loc, &S), path, sname);
    for (const auto& [fname, v] : fields) {
      check_name(fname);
      int F = 0;
      put(cg_field_write(f.fn, B, Z, S, CGNS_ENUMV(RealDouble), fname.c_str(), v.data(), &F), path,
          fmt::format("field '{}'", fname));
    }
  };
  write_solution("VertexSolution", CGNS_ENUMV(Vertex), vertex);
  write_solution("CellSolution", CGNS_ENUMV(CellCenter), center);
  const int rc = cg_close(f.fn);
  f.fn = -1;
  put(rc, path, "the end of the file (cg_close)");
}

}  // namespace

void write_cgns(const std::string& path, const MeshArrays& m) {
  write_path_atomically(path, [&](const std::string& tmp) { write_cgns_to(tmp, path, m); });
}

}  // namespace nhmd::io
