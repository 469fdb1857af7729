// nhmd_gap_gmsh IN OUT: Gmsh's fill of a gap (gap_gmsh.hpp: the files, and why a process of
// its own). One discrete surface per shell with the boundary triangles and quads as they are,
// a surface loop each, one volume of the built-in (geo) kernel over them, mesh::generate(3)
// with Gmsh's defaults. Links Gmsh and the standard library only.
// Exit 0: OUT written (with Gmsh's error in it if Gmsh failed); 2: IN unreadable or OUT not
// writable (message on stderr); 3: usage. NHMD_GAP_GMSH_VERBOSE=1 shows Gmsh's messages.
#include <gmsh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <time.h>
#include <string>
#include <utility>

#include "bench/gap_gmsh.hpp"

namespace {

using nhmd::bench::gmsh_io::Input;
using nhmd::bench::gmsh_io::Output;

double process_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void fill(const Input& in, Output& out) {
  const std::size_t nb = in.points.size();
  gmsh::model::add("nhmd_gap");
  std::vector<char> placed(nb, 0);
  std::vector<int> loops;
  std::size_t element_tag = 1;
  for (const auto& shell : in.shells) {
    const int surface = gmsh::model::addDiscreteEntity(2);
    std::vector<std::size_t> node_tags, tri_tags, tri_nodes, quad_tags, quad_nodes;
    std::vector<double> xyz;
    for (const auto& face : shell) {
      for (std::uint64_t n : face)
        if (!placed[n]) {
          placed[n] = 1;
          node_tags.push_back(n + 1);
          xyz.insert(xyz.end(), in.points[n].begin(), in.points[n].end());
        }
      auto& tags = face.size() == 3 ? tri_tags : quad_tags;
      auto& list = face.size() == 3 ? tri_nodes : quad_nodes;
      tags.push_back(element_tag++);
      for (std::uint64_t n : face) list.push_back(n + 1);
    }
    gmsh::model::mesh::addNodes(2, surface, node_tags, xyz);
    if (!tri_tags.empty()) gmsh::model::mesh::addElementsByType(surface, 2, tri_tags, tri_nodes);
    if (!quad_tags.empty()) gmsh::model::mesh::addElementsByType(surface, 3, quad_tags, quad_nodes);
    loops.push_back(gmsh::model::geo::addSurfaceLoop({surface}));
  }
  const int volume = gmsh::model::geo::addVolume(loops);
  gmsh::model::geo::synchronize();
  std::string before, after;
  gmsh::logger::getLastError(before);
  gmsh::model::mesh::generate(3);
  gmsh::logger::getLastError(after);
  if (after != before && !after.empty()) {
    out.error = "gmsh: " + after;
    return;
  }
  std::vector<std::size_t> tags;
  std::vector<double> xyz, param;
  gmsh::model::mesh::getNodes(tags, xyz, param, -1, -1, true, false);
  // Gmsh renumbers nodes as it meshes, so its nodes are matched to the boundary's by their
  // coordinates (exact: Gmsh does not move a node of a discrete surface); the others are
  // Gmsh's own, kept in tag order.
  std::map<std::array<double, 3>, std::uint64_t> at;
  for (std::size_t i = 0; i < nb; ++i) at.emplace(in.points[i], i);
  std::size_t max_tag = 0;
  for (std::size_t t : tags) max_tag = std::max(max_tag, t);
  constexpr std::uint64_t none = ~std::uint64_t{0};
  std::vector<std::uint64_t> index(max_tag + 1, none);
  std::vector<char> seen(nb, 0);
  std::vector<std::pair<std::size_t, std::size_t>> added;  // (tag, position in xyz)
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const auto it = at.find({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
    if (it == at.end()) {
      added.emplace_back(tags[i], i);
    } else {
      index[tags[i]] = it->second;
      seen[it->second] = 1;
    }
  }
  std::sort(added.begin(), added.end());
  added.erase(std::unique(added.begin(), added.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
              added.end());
  for (const auto& [t, i] : added) {
    index[t] = nb + out.added_points.size();
    out.added_points.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  }
  if (const auto missing = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 0)); missing != 0) {
    out.error = "gmsh: " + std::to_string(missing) + " of the boundary's nodes are not among Gmsh's nodes after meshing";
    return;
  }
  for (const auto& [type, k] : {std::pair{5, 8}, std::pair{6, 6}, std::pair{7, 5}, std::pair{4, 4}}) {
    std::vector<std::size_t> etags, enodes;
    gmsh::model::mesh::getElementsByType(type, etags, enodes, volume);
    for (std::size_t e = 0; e < etags.size(); ++e) {
      std::vector<std::uint64_t> cell(static_cast<std::size_t>(k));
      for (int j = 0; j < k; ++j) {
        const std::size_t t = enodes[e * k + j];
        if (t > max_tag || index[t] == none) {
          out.error = "gmsh: element node tag " + std::to_string(t) + " without a node";
          return;
        }
        cell[j] = index[t];
      }
      out.types.push_back(static_cast<std::uint64_t>(type));
      out.cells.push_back(std::move(cell));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: nhmd_gap_gmsh IN OUT (files of bench/gap_gmsh.hpp)\n");
    return 3;
  }
  Input in;
  try {
    in = nhmd::bench::gmsh_io::read_input(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nhmd_gap_gmsh: %s\n", e.what());
    return 2;
  }
  const bool verbose = std::getenv("NHMD_GAP_GMSH_VERBOSE") != nullptr;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
  gmsh::option::setNumber("General.Verbosity", verbose ? 5 : 1);
  Output out;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = process_cpu_seconds();
  try {
    fill(in, out);
  } catch (const std::exception& e) {
    out.error = std::string("gmsh: ") + e.what();
  } catch (...) {
    out.error = "gmsh: unknown exception";
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cpu_seconds = process_cpu_seconds() - c0;
  if (!out.error.empty()) out.added_points.clear(), out.types.clear(), out.cells.clear();
  gmsh::finalize();
  try {
    nhmd::bench::gmsh_io::write(argv[2], out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nhmd_gap_gmsh: %s\n", e.what());
    return 2;
  }
  return 0;
}
