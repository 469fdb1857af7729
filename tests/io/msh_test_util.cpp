#include "msh_test_util.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <regex>
#include <sstream>

namespace nhmd::test {

MeshArrays tagged_reference_mesh() {
  MeshArrays m = one_cell_of_each_type();
  const double nasty[] = {0.1 + 0.2, -0.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                          -1e-300, 1.0 / 3.0, 123456789.123456789, -2.5e-17};
  for (std::size_t i = 0; i + 2 < std::size(nasty); i += 3) m.points.push_back({nasty[i], nasty[i + 1], nasty[i + 2]});
  m.points.push_back({std::nextafter(1.0, 2.0), std::nextafter(0.0, -1.0), 4503599627370497.0});
  std::vector<std::int64_t> geo, phys;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    geo.push_back(static_cast<std::int64_t>(c) + 11);
    phys.push_back(static_cast<std::int64_t>(c / 2) + 1);
  }
  m.cell_data["gmsh:geometrical"] = geo;
  m.cell_data["gmsh:physical"] = phys;
  return m;
}

GmshInspection gmsh_inspect(const std::vector<std::string>& files, const TempDir& tmp, bool check) {
  std::string script;
  for (const auto& f : files)
    script += fmt::format(
        "Merge \"{}\";\nPrintf(\"NHMD_STATS %g %g %g %g %g %g %g\", Mesh.NbNodes, Mesh.NbTriangles, "
        "Mesh.NbQuadrangles, Mesh.NbTetrahedra, Mesh.NbHexahedra, Mesh.NbPrisms, Mesh.NbPyramids);\n",
        f);
  const std::string path = tmp.file("nhmd_inspect.geo");
  write_text_file(path, script);
  const CommandResult r =
      run_command(fmt::format("gmsh {} {} 2>&1", shell_quote(path), check ? "-check" : "-parse_and_exit"));
  GmshInspection g;
  g.exit_code = r.exit_code;
  g.output = r.output;
  g.files.resize(files.size());
  static const std::regex nodes_re(R"(^Info\s*:\s*(\d+) nodes\s*$)");
  static const std::regex elements_re(R"(^Info\s*:\s*(\d+) elements\s*$)");
  std::istringstream lines(r.output);
  std::string line;
  std::size_t current = 0;
  std::array<std::size_t, 7> previous{};
  while (std::getline(lines, line)) {
    std::smatch m;
    if (current < files.size() && std::regex_search(line, m, nodes_re)) {
      g.files[current].read_nodes = std::stoul(m[1]);
    } else if (current < files.size() && std::regex_search(line, m, elements_re)) {
      g.files[current].read_elements = std::stoul(m[1]);
    } else if (line.rfind("NHMD_STATS ", 0) == 0 && current < files.size()) {
      std::istringstream in(line.substr(11));
      std::array<std::size_t, 7> now{};
      for (auto& v : now) in >> v;
      GmshFileCounts& c = g.files[current];
      std::size_t* fields[7] = {&c.nodes, &c.triangles, &c.quads, &c.tets, &c.hexes, &c.prisms, &c.pyramids};
      for (int k = 0; k < 7; ++k) *fields[k] = now[k] - previous[k];  // statistics accumulate over merges
      previous = now;
      ++current;
    } else if (line.find("has negative volume") != std::string::npos) {
      ++g.negative;
    } else if (line.find("has zero volume") != std::string::npos) {
      ++g.zero;
    } else if (line.find("Done checking mesh coherence") != std::string::npos) {
      g.checked = true;
    }
  }
  return g;
}

CommandResult gmsh_run_geo(const TempDir& tmp, const std::string& name, const std::string& geo) {
  const std::string path = tmp.file(name + ".geo");
  write_text_file(path, geo);
  return run_command(fmt::format("gmsh {} -parse_and_exit 2>&1", shell_quote(path)));
}

std::string save_all_formats(const std::string& base) {
  return fmt::format(
      "Mesh 3;\n"
      "Mesh.MshFileVersion = 4.1; Mesh.Binary = 0; Save \"{0}_41a.msh\";\n"
      "Mesh.Binary = 1; Save \"{0}_41b.msh\";\n"
      "Mesh.MshFileVersion = 2.2; Mesh.Binary = 0; Save \"{0}_22a.msh\";\n"
      "Mesh.Binary = 1; Save \"{0}_22b.msh\";\n",
      base);
}

namespace {

// Reads each file with meshio; measures in meshio's node order (wedge = Gmsh's prism order).
constexpr const char* kMeshioScript = R"PY(
import sys
import numpy as np
import meshio

FACES = {
    "tetra": [(0, 2, 1), (0, 1, 3), (1, 2, 3), (2, 0, 3)],
    "pyramid": [(0, 3, 2, 1), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
    "wedge": [(0, 2, 1), (3, 4, 5), (0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5)],
    "hexahedron": [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
}

def measure(points, kind, cells):
    p = points[cells]
    if kind in FACES:
        ctr = p.mean(axis=1)
        vol = np.zeros(len(cells))
        for face in FACES[kind]:
            a = p[:, face[0]] - ctr
            for i in range(1, len(face) - 1):
                vol += np.einsum("ij,ij->i", a, np.cross(p[:, face[i]] - ctr, p[:, face[i + 1]] - ctr)) / 6.0
        return vol.min()
    if kind in ("triangle", "quad"):
        area = np.zeros((len(cells), 3))
        for i in range(1, cells.shape[1] - 1):
            area += 0.5 * np.cross(p[:, i] - p[:, 0], p[:, i + 1] - p[:, 0])
        return np.linalg.norm(area, axis=1).min()
    if kind == "line":
        return np.linalg.norm(p[:, 1] - p[:, 0], axis=1).min()
    return 0.0

for name in sys.argv[1:]:
    print("file " + name)
    try:
        mesh = meshio.read(name)
    except Exception as e:
        print("error " + type(e).__name__ + ": " + str(e).replace("\n", " "))
        continue
    points = np.asarray(mesh.points, dtype=float)
    if points.shape[1] == 2:
        points = np.hstack([points, np.zeros((len(points), 1))])
    print("points %d" % len(points))
    for block in mesh.cells:
        data = np.asarray(block.data, dtype=np.int64)
        if len(data):
            print("block %s %d %r" % (block.type, len(data), float(measure(points, block.type, data))))
    for key, arrays in mesh.cell_data.items():
        values = np.concatenate([np.asarray(a).ravel() for a in arrays]) if arrays else np.array([])
        if values.dtype.kind in "iu":
            print("cell_data " + key + "".join(" %d" % v for v in values))
)PY";

}  // namespace

std::vector<MeshioFile> meshio_read(const std::vector<std::string>& files, const TempDir& tmp, std::string* raw_output) {
  const std::string script = tmp.file("nhmd_meshio_read.py");
  write_text_file(script, kMeshioScript);
  std::string cmd = fmt::format("{} {}", meshio_python, shell_quote(script));
  for (const auto& f : files) cmd += " " + shell_quote(f);
  const CommandResult r = run_command(cmd + " 2>&1");
  if (raw_output != nullptr) *raw_output = r.output;
  std::vector<MeshioFile> out;
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "file") {
      out.emplace_back();
      out.back().ok = true;
    } else if (out.empty()) {
      continue;
    } else if (key == "error") {
      out.back().ok = false;
      out.back().error = line;
    } else if (key == "points") {
      in >> out.back().points;
    } else if (key == "block") {
      std::string type, measure;
      std::size_t n = 0;
      in >> type >> n >> measure;
      out.back().counts[type] += n;
      const double v = std::strtod(measure.c_str(), nullptr);
      auto [it, fresh] = out.back().min_measure.try_emplace(type, v);
      if (!fresh) it->second = std::min(it->second, v);
    } else if (key == "cell_data") {
      std::string name;
      in >> name;
      auto& values = out.back().cell_data[name];
      std::int64_t v = 0;
      while (in >> v) values.push_back(v);
    }
  }
  return out;
}

}  // namespace nhmd::test
