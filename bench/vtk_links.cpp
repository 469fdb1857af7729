#include "vtk_links.hpp"

#include <vtkCellArray.h>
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
  bool built = false;
};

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
