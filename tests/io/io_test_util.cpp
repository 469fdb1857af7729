#include "io_test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace nhmd::test {
namespace {

using P = std::array<double, 3>;

// Reference cells in internal (Gmsh) order, each of positive orientation.
const std::vector<std::pair<CellType, std::vector<P>>>& reference_cells() {
  static const std::vector<std::pair<CellType, std::vector<P>>> cells = {
      {CellType::hexahedron, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}},
      {CellType::prism, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}}},
      {CellType::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}}},
      {CellType::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
      {CellType::quadrilateral, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
      {CellType::triangle, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
      {CellType::line, {{0, 0, 0}, {1, 0.5, 0.25}}},
  };
  return cells;
}

// Affine map of positive determinant (1.261) that keeps z = const planes, so 2D cells stay
// counter-clockwise seen from +z.
P map_point(const P& r, std::size_t cell) {
  const P q = {r[0] + 1.5 * static_cast<double>(cell), r[1] + 0.25 * static_cast<double>(cell), r[2]};
  return {1.1 * q[0] + 0.2 * q[1] + 0.05 * q[2] + 0.1,
          0.1 * q[0] + 0.9 * q[1] + 0.3 * q[2] - 2.3,
          1.3 * q[2] + 3.7};
}

double det3(const P& a, const P& b, const P& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

P sub(const P& a, const P& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

}  // namespace

MeshArrays one_cell_of_each_type() {
  MeshArrays m;
  const auto& cells = reference_cells();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::vector<index_t> nodes;
    for (const P& r : cells[c].second) {
      nodes.push_back(static_cast<index_t>(m.points.size()));
      m.points.push_back(map_point(r, c));
    }
    m.add_cell(cells[c].first, nodes);
  }
  return m;
}

::testing::AssertionResult same_mesh(const MeshArrays& a, const MeshArrays& b) {
  if (a.points.size() != b.points.size())
    return ::testing::AssertionFailure() << "point counts differ: " << a.points.size() << " vs " << b.points.size();
  for (std::size_t i = 0; i < a.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (std::bit_cast<std::uint64_t>(a.points[i][k]) != std::bit_cast<std::uint64_t>(b.points[i][k]))
        return ::testing::AssertionFailure() << fmt::format("point {} coordinate {} differs: {} vs {}", i, k,
                                                            a.points[i][k], b.points[i][k]);
  if (a.cell_types != b.cell_types) return ::testing::AssertionFailure() << "cell types differ";
  if (a.offsets != b.offsets) return ::testing::AssertionFailure() << "cell offsets differ";
  for (std::size_t i = 0; i < a.connectivity.size(); ++i)
    if (a.connectivity[i] != b.connectivity[i])
      return ::testing::AssertionFailure() << fmt::format("connectivity entry {} differs: {} vs {}", i, a.connectivity[i],
                                                          b.connectivity[i]);
  if (a.cell_data.size() != b.cell_data.size()) {
    std::string ka, kb;
    for (const auto& [k, v] : a.cell_data) ka += " '" + k + "'";
    for (const auto& [k, v] : b.cell_data) kb += " '" + k + "'";
    return ::testing::AssertionFailure() << "cell data names differ:" << ka << " vs" << kb;
  }
  for (const auto& [k, v] : a.cell_data) {
    auto it = b.cell_data.find(k);
    if (it == b.cell_data.end()) return ::testing::AssertionFailure() << "cell data '" << k << "' missing";
    if (it->second != v) return ::testing::AssertionFailure() << "cell data '" << k << "' differs";
  }
  return ::testing::AssertionSuccess();
}

double signed_volume(const MeshArrays& m, std::size_t c) {
  const CellDescriptor& d = descriptor(m.cell_types[c]);
  if (d.dimension != 3) return 0;
  const auto nodes = m.cell(c);
  P ctr{0, 0, 0};
  for (index_t v : nodes)
    for (int k = 0; k < 3; ++k) ctr[k] += m.points[v][k] / static_cast<double>(nodes.size());
  double vol = 0;
  for (int f = 0; f < d.num_faces; ++f) {
    const LocalFace& face = d.faces[f];
    const P a = sub(m.points[nodes[face.nodes[0]]], ctr);
    for (int i = 1; i + 1 < face.size; ++i)
      vol += det3(a, sub(m.points[nodes[face.nodes[i]]], ctr), sub(m.points[nodes[face.nodes[i + 1]]], ctr)) / 6.0;
  }
  return vol;
}

std::map<std::string, std::size_t> MeshioReport::counts() const {
  std::map<std::string, std::size_t> n;
  for (const auto& b : blocks) n[b.type] += b.count;
  return n;
}

double MeshioReport::min_measure(const std::string& type) const {
  double m = std::numeric_limits<double>::infinity();
  for (const auto& b : blocks)
    if (b.type == type) m = std::min(m, b.min_measure);
  return m;
}

namespace {

// Parses one report's lines into `rep` (unknown lines are kept in rep.output only).
void parse_report_line(const std::string& line, MeshioReport& rep) {
  std::istringstream in(line);
  std::string key;
  in >> key;
  if (key == "points") {
    in >> rep.points;
  } else if (key == "block") {
    MeshioBlock b;
    std::string measure;
    in >> b.type >> b.count >> measure;
    b.min_measure = std::strtod(measure.c_str(), nullptr);
    rep.blocks.push_back(b);
  } else if (key == "cell_data") {
    std::string name;
    in >> name;
    auto& values = rep.cell_data[name];
    std::int64_t v = 0;
    while (in >> v) values.push_back(v);
  }
}

std::string script_path() { return std::string(NHMD_SOURCE_DIR) + "/tests/io/meshio_volumes.py"; }

}  // namespace

MeshioReport meshio_report(const std::string& file, const std::string& meshio_format) {
  std::string cmd = fmt::format("{} {} {}", meshio_python, shell_quote(script_path()), shell_quote(file));
  if (!meshio_format.empty()) cmd += " " + shell_quote(meshio_format);
  const CommandResult run = run_command(cmd + " 2>&1");
  MeshioReport rep;
  rep.exit_code = run.exit_code;
  rep.output = run.output;
  std::istringstream lines(run.output);
  std::string line;
  while (std::getline(lines, line)) parse_report_line(line, rep);
  return rep;
}

std::vector<MeshioReport> meshio_reports(const std::vector<std::string>& files) {
  std::string cmd = fmt::format("{} {} --many", meshio_python, shell_quote(script_path()));
  for (const auto& f : files) cmd += " " + shell_quote(f);
  const CommandResult run = run_command(cmd + " 2>&1");
  std::vector<MeshioReport> reps(files.size());
  std::size_t i = files.size();  // index of the report being read
  std::istringstream lines(run.output);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("file ", 0) == 0) {
      i = (i == files.size()) ? 0 : i + 1;
      continue;
    }
    if (i >= files.size()) continue;
    if (line.rfind("status ", 0) == 0) {
      reps[i].exit_code = std::atoi(line.c_str() + 7);
      continue;
    }
    reps[i].output += line + "\n";
    parse_report_line(line, reps[i]);
  }
  for (auto& r : reps)
    if (r.exit_code == -1) r.output += "(no report: the python run printed)\n" + run.output;
  return reps;
}

}  // namespace nhmd::test
