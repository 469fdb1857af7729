#include "msh_test_util.hpp"

#include <fmt/format.h>

#include <regex>
#include <sstream>

namespace nhmd::test {

GmshCounts gmsh_counts(const std::string& mesh_file, const TempDir& tmp) {
  const std::string script = tmp.file("nhmd_counts.geo");
  write_text_file(script, fmt::format(
                              "Merge \"{}\";\n"
                              "Printf(\"NHMD_STATS %g %g %g %g %g %g %g\", Mesh.NbNodes, Mesh.NbTriangles, "
                              "Mesh.NbQuadrangles, Mesh.NbTetrahedra, Mesh.NbHexahedra, Mesh.NbPrisms, "
                              "Mesh.NbPyramids);\n",
                              mesh_file));
  const CommandResult r = run_command(fmt::format("gmsh {} -parse_and_exit 2>&1", shell_quote(script)));
  GmshCounts c;
  c.exit_code = r.exit_code;
  c.output = r.output;
  static const std::regex nodes_re(R"(Info\s*:\s*(\d+) nodes\s*$)");
  static const std::regex elements_re(R"(Info\s*:\s*(\d+) elements\s*$)");
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_search(line, m, nodes_re)) c.read_nodes = std::stoul(m[1]);
    else if (std::regex_search(line, m, elements_re)) c.read_elements = std::stoul(m[1]);
    else if (line.rfind("NHMD_STATS ", 0) == 0) {
      std::istringstream in(line.substr(11));
      in >> c.nodes >> c.triangles >> c.quads >> c.tets >> c.hexes >> c.prisms >> c.pyramids;
    }
  }
  return c;
}

GmshCheck gmsh_check(const std::string& mesh_file) {
  const CommandResult r = run_command(fmt::format("gmsh {} -check 2>&1", shell_quote(mesh_file)));
  GmshCheck c;
  c.exit_code = r.exit_code;
  c.output = r.output;
  std::istringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.find("has negative volume") != std::string::npos) ++c.negative;
    if (line.find("has zero volume") != std::string::npos) ++c.zero;
    if (line.find("Done reading") != std::string::npos) c.read_ok = true;
  }
  return c;
}

CommandResult gmsh_mesh(const TempDir& tmp, const std::string& name, const std::string& geo,
                        const std::string& args, const std::string& out) {
  const std::string path = tmp.file(name + ".geo");
  write_text_file(path, geo);
  return run_command(fmt::format("gmsh {} -3 {} -o {} 2>&1", shell_quote(path), args, shell_quote(out)));
}

}  // namespace nhmd::test
