#include "vtk_links.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkHexahedron.h>
#include <vtkPyramid.h>
#include <vtkTetra.h>
#include <vtkWedge.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLinksTemplate.h>
#include <vtkTypeInt32Array.h>

#include <algorithm>

namespace nhmd::bench {

namespace {
// The template keeps its arrays protected; the benchmark only reads where they are.
struct ExposedLinks : vtkStaticCellLinksTemplate<int> {
  const int* links_array() const { return this->Links; }
  const int* offsets_array() const { return this->Offsets; }
};
}  // namespace

struct VtkLinks::Impl {
  vtkNew<vtkCellArray> cells;
  vtkIdType num_points = 0;
  vtkIdType num_cells = 0;
  mutable ExposedLinks links;  // its getters are not const
  mutable vtkNew<vtkIdList> scratch;
  mutable std::vector<vtkIdType> ring;
  bool built = false;
  std::vector<std::uint8_t> types;  // empty: every cell a hexahedron
  const std::int32_t* conn = nullptr;
  const std::int32_t* offs = nullptr;
  int type(vtkIdType c) const { return types.empty() ? static_cast<int>(VTK_HEXAHEDRON) : types[static_cast<std::size_t>(c)]; }
};

namespace {
// The static tables of VTK's cell classes, by VTK type id.
struct CellTables {
  int edges = 0, faces = 0, valence = 0;
  const vtkIdType* (*edge)(vtkIdType) = nullptr;
  const vtkIdType* (*face)(vtkIdType) = nullptr;  // up to 4 ids, a shorter face ends with -1
  const vtkIdType* (*ring)(vtkIdType) = nullptr;  // up to `valence` ids, a shorter ring ends with -1
};
template <class Cell>
CellTables tables_of(int valence) {
  return {static_cast<int>(Cell::NumberOfEdges), static_cast<int>(Cell::NumberOfFaces), valence,
          &Cell::GetEdgeArray, &Cell::GetFaceArray, &Cell::GetPointToOneRingPointsArray};
}
const CellTables& tables(int vtk_type) {
  static const CellTables hex = tables_of<vtkHexahedron>(3), wedge = tables_of<vtkWedge>(3),
                          pyramid = tables_of<vtkPyramid>(4), tetra = tables_of<vtkTetra>(3), none{};
  switch (vtk_type) {
    case VTK_HEXAHEDRON: return hex;
    case VTK_WEDGE: return wedge;
    case VTK_PYRAMID: return pyramid;
    case VTK_TETRA: return tetra;
    default: return none;
  }
}
// Tetra rows hold 3 ids; wedge and pyramid rows 4 (a triangle's padded with -1); hex rows 4.
int face_size(int vtk_type, const vtkIdType* f) {
  if (vtk_type == VTK_TETRA) return 3;
  if (vtk_type == VTK_HEXAHEDRON) return 4;
  return f[3] < 0 ? 3 : 4;
}
}  // namespace

namespace {
vtkSmartPointer<vtkTypeInt32Array> to_vtk(const VtkLinks::Ids& ids) {
  auto a = vtkSmartPointer<vtkTypeInt32Array>::New();
  a->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
  std::copy(ids.begin(), ids.end(), a->GetPointer(0));
  return a;
}
}  // namespace

VtkLinks::VtkLinks(std::size_t num_points, const Ids& offsets, const Ids& connectivity)
    : impl_(std::make_unique<Impl>()) {
  impl_->cells->Use32BitStorage();
  impl_->cells->SetData(to_vtk(offsets), to_vtk(connectivity));
  impl_->num_points = static_cast<vtkIdType>(num_points);
  impl_->num_cells = static_cast<vtkIdType>(offsets.size()) - 1;
  impl_->conn = static_cast<vtkTypeInt32Array*>(impl_->cells->GetConnectivityArray())->GetPointer(0);
  impl_->offs = static_cast<vtkTypeInt32Array*>(impl_->cells->GetOffsetsArray())->GetPointer(0);
}

VtkLinks::VtkLinks(std::size_t num_points, const Ids& offsets, const Ids& connectivity, std::vector<std::uint8_t> vtk_types)
    : VtkLinks(num_points, offsets, connectivity) {
  impl_->types = std::move(vtk_types);
}

VtkLinks::~VtkLinks() = default;

void VtkLinks::build(bool threaded) {
  if (threaded)
    impl_->links.ThreadedBuildLinks(impl_->num_points, impl_->num_cells, impl_->cells);
  else
    impl_->links.SerialBuildLinks(impl_->num_points, impl_->num_cells, impl_->cells);
  impl_->built = true;
}

void VtkLinks::clear() {
  impl_->links.Initialize();
  impl_->built = false;
}

std::size_t VtkLinks::links_bytes() const {
  // Links has LinksSize + 1 entries and Offsets NumPts + 1 (vtkStaticCellLinksTemplate.txx).
  return impl_->built ? (impl_->cells->GetNumberOfConnectivityIds() + 1 + impl_->num_points + 1) * sizeof(int) : 0;
}

std::size_t VtkLinks::cell_array_bytes() const {
  return static_cast<std::size_t>(impl_->cells->GetConnectivityArray()->GetNumberOfValues() +
                                  impl_->cells->GetOffsetsArray()->GetNumberOfValues()) *
         sizeof(std::int32_t);
}

const std::int32_t* VtkLinks::links_array() const { return impl_->built ? impl_->links.links_array() : nullptr; }
const std::int32_t* VtkLinks::offsets_array() const { return impl_->built ? impl_->links.offsets_array() : nullptr; }
std::size_t VtkLinks::num_links() const {
  return static_cast<std::size_t>(impl_->cells->GetNumberOfConnectivityIds()) + 1;
}
std::size_t VtkLinks::num_offsets() const { return static_cast<std::size_t>(impl_->num_points) + 1; }

std::uint64_t VtkLinks::node_query_batch(const Ids& nodes) const {
  std::uint64_t sum = 0;
  auto& links = impl_->links;
  for (std::int32_t n : nodes) {
    const int* cells = links.GetCells(n);
    for (vtkIdType j = 0, e = links.GetNcells(n); j < e; ++j) sum += static_cast<std::uint64_t>(cells[j]);
  }
  return sum;
}

std::uint64_t VtkLinks::edge_query_batch(const Edges& edges) const {
  std::uint64_t sum = 0;
  vtkIdList* out = impl_->scratch;
  for (const auto& e : edges) {
    const vtkIdType pts[2] = {static_cast<vtkIdType>(e[0]), static_cast<vtkIdType>(e[1])};
    impl_->links.GetCells(2, pts, out);
    for (vtkIdType j = 0, k = out->GetNumberOfIds(); j < k; ++j) sum += static_cast<std::uint64_t>(out->GetId(j));
  }
  return sum;
}

std::uint64_t VtkLinks::edge_local_batch(const Edges& edges) const {
  std::uint64_t sum = 0;
  vtkIdList* out = impl_->scratch;
  const std::int32_t* conn = impl_->conn;
  const std::int32_t* offs = impl_->offs;
  for (const auto& e : edges) {
    const vtkIdType pts[2] = {static_cast<vtkIdType>(e[0]), static_cast<vtkIdType>(e[1])};
    impl_->links.GetCells(2, pts, out);
    for (vtkIdType j = 0, k = out->GetNumberOfIds(); j < k; ++j) {
      const vtkIdType c = out->GetId(j);
      const std::int32_t* p = conn + offs[c];
      const CellTables& t = tables(impl_->type(c));
      for (int le = 0; le < t.edges; ++le) {
        const vtkIdType* ev = t.edge(le);
        const std::int32_t u = p[ev[0]], v = p[ev[1]];
        if ((u == e[0] && v == e[1]) || (u == e[1] && v == e[0])) sum += static_cast<std::uint64_t>(c + le);
      }
    }
  }
  return sum;
}

std::uint64_t VtkLinks::face_query_batch(const Edges& cell_faces) const {
  std::uint64_t sum = 0;
  vtkIdList* out = impl_->scratch;
  const std::int32_t* conn = impl_->conn;
  const std::int32_t* offs = impl_->offs;
  for (const auto& q : cell_faces) {
    const vtkIdType c = q[0];
    const std::int32_t* p = conn + offs[c];
    const vtkIdType* f = tables(impl_->type(c)).face(q[1]);
    const int n = face_size(impl_->type(c), f);
    vtkIdType pts[4];
    for (int i = 0; i < n; ++i) pts[i] = p[f[i]];
    impl_->links.GetCells(n, pts, out);
    for (vtkIdType j = 0, k = out->GetNumberOfIds(); j < k; ++j)
      if (out->GetId(j) != c) sum += static_cast<std::uint64_t>(out->GetId(j));
  }
  return sum;
}

std::uint64_t VtkLinks::node_nodes_batch(const Ids& nodes) const {
  std::uint64_t sum = 0;
  auto& links = impl_->links;
  std::vector<vtkIdType>& ring = impl_->ring;
  const std::int32_t* conn = impl_->conn;
  const std::int32_t* offs = impl_->offs;
  for (std::int32_t n : nodes) {
    ring.clear();
    const int* cells = links.GetCells(n);
    for (vtkIdType j = 0, e = links.GetNcells(n); j < e; ++j) {
      const vtkIdType c = cells[j];
      const std::int32_t* p = conn + offs[c];
      const int size = offs[c + 1] - offs[c];
      const CellTables& t = tables(impl_->type(c));
      int local = 0;
      while (local < size && p[local] != n) ++local;
      const vtkIdType* r = t.ring(local);
      for (int i = 0; i < t.valence && r[i] >= 0; ++i) ring.push_back(p[r[i]]);
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    for (vtkIdType m : ring) sum += static_cast<std::uint64_t>(m);
  }
  return sum;
}

int VtkLinks::vtk_face_of(std::int32_t cell, const std::vector<std::int32_t>& nodes) const {
  const std::int32_t* p = impl_->conn + impl_->offs[cell];
  const CellTables& t = tables(impl_->type(cell));
  std::vector<std::int32_t> want(nodes);
  std::sort(want.begin(), want.end());
  for (int lf = 0; lf < t.faces; ++lf) {
    const vtkIdType* f = t.face(lf);
    std::vector<std::int32_t> have;
    for (int i = 0, n = face_size(impl_->type(cell), f); i < n; ++i) have.push_back(p[f[i]]);
    std::sort(have.begin(), have.end());
    if (have == want) return lf;
  }
  return -1;
}

std::vector<std::array<std::int64_t, 3>> VtkLinks::edge_locals(std::int32_t a, std::int32_t b) const {
  std::vector<std::array<std::int64_t, 3>> out;
  for (std::int64_t c : edge_cells(a, b)) {
    const std::int32_t* p = impl_->conn + impl_->offs[c];
    const CellTables& t = tables(impl_->type(c));
    for (int le = 0; le < t.edges; ++le) {
      const vtkIdType* ev = t.edge(le);
      const std::int32_t u = p[ev[0]], v = p[ev[1]];
      if ((u == a && v == b) || (u == b && v == a)) out.push_back({c, std::min(u, v), std::max(u, v)});
    }
  }
  return out;
}

std::vector<std::int64_t> VtkLinks::face_cells(std::int32_t cell, std::int32_t face) const {
  const std::int32_t* p = impl_->conn + impl_->offs[cell];
  const vtkIdType* f = tables(impl_->type(cell)).face(face);
  const int n = face_size(impl_->type(cell), f);
  vtkIdType pts[4];
  for (int i = 0; i < n; ++i) pts[i] = p[f[i]];
  impl_->links.GetCells(n, pts, impl_->scratch);
  std::vector<std::int64_t> out;
  for (vtkIdType j = 0; j < impl_->scratch->GetNumberOfIds(); ++j)
    if (impl_->scratch->GetId(j) != cell) out.push_back(impl_->scratch->GetId(j));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::int64_t> VtkLinks::node_nodes(std::int32_t node) const {
  (void)node_nodes_batch(Ids{node});
  return std::vector<std::int64_t>(impl_->ring.begin(), impl_->ring.end());
}

std::vector<std::int64_t> VtkLinks::node_cells(std::int32_t node) const {
  const int* cells = impl_->links.GetCells(node);
  std::vector<std::int64_t> out(cells, cells + impl_->links.GetNcells(node));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::int64_t> VtkLinks::edge_cells(std::int32_t a, std::int32_t b) const {
  const vtkIdType pts[2] = {static_cast<vtkIdType>(a), static_cast<vtkIdType>(b)};
  impl_->links.GetCells(2, pts, impl_->scratch);
  std::vector<std::int64_t> out;
  for (vtkIdType j = 0; j < impl_->scratch->GetNumberOfIds(); ++j) out.push_back(impl_->scratch->GetId(j));
  std::sort(out.begin(), out.end());
  return out;
}

std::string VtkLinks::smp_backend() {
  return std::string(vtkSMPTools::GetBackend()) + ", " +
         std::to_string(vtkSMPTools::GetEstimatedNumberOfThreads()) + " threads";
}

}  // namespace nhmd::bench
