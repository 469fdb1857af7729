// TetGen wrapper (see tetgen_wrap.hpp). TETLIBRARY makes terminatetetgen throw an int
// instead of calling exit(): every call into the library catches it.
#define TETLIBRARY
#include <tetgen.h>

#include "reference/tetgen_wrap.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <random>
#include <regex>
#include <stdexcept>
#include <unistd.h>

#include "io/file_util.hpp"

namespace nhmd::ref::tetgen {
namespace {
// tetrahedralize() re-initialises the predicates with a static filter sized for its input;
// orient3d() of this wrapper must stay exact for any coordinates, so it resets them.
void exact_predicates_without_filter() { exactinit(0, 0, 1, 1.0, 1.0, 1.0); }
}  // namespace

TetMesh tetrahedralize(const Plc& plc, const std::string& switches, const std::vector<std::array<double, 4>>& regions) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(plc.points.size());
  in.pointlist = new REAL[3 * plc.points.size()];
  for (std::size_t i = 0; i < plc.points.size(); ++i)
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = plc.points[i][k];
  in.numberoffacets = static_cast<int>(plc.triangles.size());
  in.facetlist = new tetgenio::facet[plc.triangles.size()];
  in.facetmarkerlist = new int[plc.triangles.size()];
  for (std::size_t f = 0; f < plc.triangles.size(); ++f) {
    tetgenio::facet& fa = in.facetlist[f];
    fa.numberofpolygons = 1;
    fa.polygonlist = new tetgenio::polygon[1];
    fa.numberofholes = 0;
    fa.holelist = nullptr;
    fa.polygonlist[0].numberofvertices = 3;
    fa.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) fa.polygonlist[0].vertexlist[k] = static_cast<int>(plc.triangles[f][k]);
    in.facetmarkerlist[f] = plc.markers.empty() ? 1 : plc.markers[f];
  }
  if (!regions.empty()) {
    in.numberofregions = static_cast<int>(regions.size());
    in.regionlist = new REAL[5 * regions.size()];
    for (std::size_t r = 0; r < regions.size(); ++r) {
      for (int k = 0; k < 4; ++k) in.regionlist[5 * r + k] = regions[r][k];
      in.regionlist[5 * r + 4] = -1;  // no volume constraint
    }
  }
  std::string sw = switches;
  try {
    tetgenbehavior b;
    if (!b.parse_commandline(sw.data())) throw std::runtime_error("tetgen: bad switches " + switches);
    ::tetrahedralize(&b, &in, &out);
    exact_predicates_without_filter();
  } catch (int code) {
    exact_predicates_without_filter();
    throw std::runtime_error(fmt::format("tetgen: error code {} (switches {})", code, switches));
  }
  TetMesh m;
  m.points.resize(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
    m.points[i] = {out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]};
  const int base = out.firstnumber;
  m.tets.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k) m.tets[t][k] = out.tetrahedronlist[t * out.numberofcorners + k] - base;
  if (out.neighborlist) {
    m.neighbors.resize(out.numberoftetrahedra);
    for (int t = 0; t < out.numberoftetrahedra; ++t)
      for (int k = 0; k < 4; ++k) {
        const int n = out.neighborlist[4 * t + k];
        m.neighbors[t][k] = n < base ? -1 : n - base;
      }
  }
  if (out.numberoftetrahedronattributes > 0) {
    m.attributes.resize(out.numberoftetrahedra);
    for (int t = 0; t < out.numberoftetrahedra; ++t)
      m.attributes[t] = out.tetrahedronattributelist[t * out.numberoftetrahedronattributes];
  }
  for (int f = 0; f < out.numberoftrifaces; ++f) {
    std::array<int, 3> s{out.trifacelist[3 * f] - base, out.trifacelist[3 * f + 1] - base,
                         out.trifacelist[3 * f + 2] - base};
    std::sort(s.begin(), s.end());
    m.subfaces.push_back(s);
    m.subface_markers.push_back(out.trifacemarkerlist ? out.trifacemarkerlist[f] : 0);
  }
  return m;
}

namespace {
/// One `tetgen -d` run on plc with its points written in the order `order` (a permutation of
/// the point ids; the triangles renumbered to match). Returns TetGen's output and exit status.
std::pair<std::string, int> run_detect(const Plc& plc, const std::vector<std::size_t>& order) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("nhmd_tetgen_{}_{}", static_cast<long>(::getpid()), counter++);
  std::filesystem::create_directories(dir);
  const auto file = dir / "plc.smesh";
  {
    std::vector<std::size_t> where(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) where[order[k]] = k;
    std::ofstream o(file);
    o << plc.points.size() << " 3 0 0\n";
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto& q = plc.points[order[k]];
      o << k << ' ' << io::format_double(q[0]) << ' ' << io::format_double(q[1]) << ' ' << io::format_double(q[2])
        << '\n';
    }
    o << plc.triangles.size() << " 0\n";
    for (const auto& t : plc.triangles) o << "3 " << where[t[0]] << ' ' << where[t[1]] << ' ' << where[t[2]] << '\n';
    o << "0\n0\n";
    if (!o) throw std::runtime_error("tetgen: cannot write " + file.string());
  }
  std::string output;
  const std::string cmd = fmt::format("cd '{}' && tetgen -d plc.smesh 2>&1", dir.string());
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("tetgen: cannot run the tetgen program");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int rc = ::pclose(p);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return {output, rc};
}
}  // namespace

SelfIntersectionReport detect_self_intersections(const Plc& plc) {
  // TetGen 1.5.0's -d can stop on an assertion (tetgen.cxx:11026, `locate`) for some inputs,
  // points on a grid among them, depending on the order the points come in; the answer does not
  // depend on that order. So where a run gives no report, the same PLC is run again with its
  // points reversed, then in two seeded shuffles; all four failing is an error with every output.
  std::vector<std::size_t> order(plc.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::string outputs;
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (attempt == 1) std::reverse(order.begin(), order.end());
    if (attempt >= 2) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(20261217 + attempt));
      std::shuffle(order.begin(), order.end(), rng);
    }
    auto [output, rc] = run_detect(plc, order);
    SelfIntersectionReport r;
    r.output = output;
    std::smatch mt;
    if (std::regex_search(r.output, mt, std::regex(R"(Found (\d+) pairs of faces are intersecting)"))) {
      r.intersecting_pairs = std::stol(mt[1]);
      return r;
    }
    if (r.output.find("No faces are intersecting") != std::string::npos) {
      r.intersecting_pairs = 0;
      return r;
    }
    outputs += fmt::format("attempt {} (exit status {}):\n{}", attempt + 1, rc, output);
  }
  throw std::runtime_error(fmt::format("tetgen -d: unexpected report in 4 point orders:\n{}", outputs));
}

double orient3d(const Point& a, const Point& b, const Point& c, const Point& d) {
  static const bool init = (exact_predicates_without_filter(), true);
  (void)init;
  Point A = a, B = b, C = c, D = d;
  return ::orient3d(A.data(), B.data(), C.data(), D.data());
}

}  // namespace nhmd::ref::tetgen
