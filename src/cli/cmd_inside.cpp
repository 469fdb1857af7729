// nhmd inside SURFACE POINTS [--threads N]: the exact inside test of paper 3.1 from the
// command line. SURFACE is any mesh file (a closed surface, or a volume whose boundary is
// used); POINTS holds one point per line as "x y z". Prints one word per point, in order:
// inside, outside or boundary. Blank lines and lines starting with '#' carry no point and
// print nothing; any other line that is not exactly three finite numbers is an error (exit 2,
// file:line).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "insert/inside.hpp"
#include "insert/tool_surface.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::cli {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// Parses POINTS (see the header comment). Throws InputError naming file:line.
std::vector<geo::Point3> parse_points(std::string_view text, const std::string& file) {
  std::vector<geo::Point3> out;
  std::uint64_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    ++line_no;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    std::size_t i = 0;
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size() || line[i] == '#') continue;
    geo::Point3 p{};
    int n = 0;
    while (i < line.size()) {
      std::size_t j = i;
      while (j < line.size() && !is_blank(line[j])) ++j;
      const std::string_view tok = line.substr(i, j - i);
      if (n == 3)
        throw InputError(at_line(file, line_no) + "expected 3 numbers \"x y z\", found more: '" + std::string(line) + "'");
      double v = 0;
      const char* b = tok.data() + (tok.size() > 1 && tok[0] == '+' ? 1 : 0);
      const auto r = std::from_chars(b, tok.data() + tok.size(), v);
      if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || !std::isfinite(v))
        throw InputError(at_line(file, line_no) + "not a finite number: '" + std::string(tok) + "'");
      p[n++] = v;
      i = j;
      while (i < line.size() && is_blank(line[i])) ++i;
    }
    if (n != 3)
      throw InputError(at_line(file, line_no) + "expected 3 numbers \"x y z\", found " + std::to_string(n));
    out.push_back(p);
  }
  return out;
}

}  // namespace

Command add_inside(CLI::App& root) {
  auto* app = root.add_subcommand(
      "inside",
      "Classify points against a closed surface (or a volume mesh's boundary): prints inside, outside or boundary "
      "per point, exactly (paper 3.1: +x ray parity with exact predicates and symbolic perturbation)");
  struct Args {
    std::string surface, points;
    unsigned threads = 1;
  };
  auto a = std::make_shared<Args>();
  app->add_option("SURFACE", a->surface,
                  "Tool mesh (.vtk .vtu .msh .mesh .e .exo .cgns .off .obj .stl .ply): a closed, consistently oriented surface, "
                  "or a volume mesh whose boundary is used")
      ->required();
  app->add_option("POINTS", a->points,
                  "Text file, one point per line as 'x y z'; blank lines and lines starting with '#' are skipped "
                  "and print nothing")
      ->required();
  app->add_option("--threads", a->threads, "Worker threads (0: all cores); the output does not depend on it")
      ->capture_default_str();
  app->footer(
      "Output: one word per point line, in input order. Exit 0 on success, 2 if SURFACE is not closed or not "
      "consistently oriented (the open edges are named) or POINTS has a bad line (file:line).");
  return {app, [a]() {
            const MeshArrays mesh = read_input(a->surface);
            const insert::ToolSurface surface = insert::build_tool_surface(mesh, a->surface);
            const std::vector<geo::Point3> points = parse_points(io::read_file_bytes(a->points), a->points);
            const insert::InsideTest test(surface);
            const std::vector<insert::Side> sides = test.classify(points, a->threads);
            std::string out;
            out.reserve(sides.size() * 8);
            for (insert::Side s : sides) {
              out += insert::to_string(s);
              out += '\n';
            }
            if (std::fwrite(out.data(), 1, out.size(), stdout) != out.size() || std::fflush(stdout) != 0)
              throw std::runtime_error("cannot write to standard output");
            return 0;
          }};
}

}  // namespace nhmd::cli
