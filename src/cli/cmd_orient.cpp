// nhmd orient IN OUT: the 2D cells of IN made consistently oriented (the orientation rule,
// README "Orientation"), each closed component with positive enclosed volume, decided exactly
// (mesh/orient_surface.hpp). Prints one line for the whole and one per component that was not
// a closed, already outward surface. Exit 0 written; 1 a component could not be oriented (non
// orientable or zero enclosed volume: named, nothing written); 2 bad input (unreadable, or no
// 2D cell); 3 usage (OUT's format or folder, checked before IN is read).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "mesh/orient_surface.hpp"

namespace nhmd::cli {
namespace {

void validate_output(const std::string& out) {
  const std::string ext = io::extension_of(out);
  if (ext == "gz" || !io::is_supported_extension(ext))
    throw UsageError(fmt::format("orient: OUT {}: unsupported format '.{}' (known: .vtk .vtu .msh .mesh .e .exo "
                                 ".cgns .node .ele .face .off .obj .stl .ply)",
                                 out, ext));
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(out, ec)) throw UsageError(fmt::format("orient: OUT {}: is a folder, not a file", out));
  const fs::path dir = fs::path(out).parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw UsageError(fmt::format("orient: OUT {}: folder '{}' does not exist", out, dir.string()));
}

std::string describe(const MeshArrays& m, std::size_t i, const OrientComponent& c) {
  using K = OrientComponent::Kind;
  std::string s = fmt::format("component {} (first cell {}): {}, {} 2D cells", i + 1, m.typed_cell_name(c.first_cell),
                              kind_name(c.kind), c.cells);
  const std::string edge = m.node_list({c.witness.a, c.witness.b});
  switch (c.kind) {
    case K::closed: s += fmt::format(", {} reversed, positive enclosed volume", c.reversed); break;
    case K::open:
      s += fmt::format(": {} edge(s) used an odd number of times (first: nodes {}); made consistent, {} reversed, "
                       "the orientation of the majority of its cells kept (an open surface has no inside)",
                       c.odd_edges, edge, c.reversed);
      break;
    case K::unbalanced:
      s += fmt::format(": non-manifold edge (nodes {}) used {} times, {} in one direction; made consistent, {} "
                       "reversed, the orientation of the majority of its cells kept (no enclosed volume)",
                       edge, c.witness.uses, c.witness.forward, c.reversed);
      break;
    case K::non_orientable:
      s += fmt::format(": no orientation keeps the rule (orienting across its manifold edges meets itself reversed "
                       "at the edge of nodes {})",
                       edge);
      break;
    case K::zero_volume: s += ": it encloses zero volume (exactly), so it has no outward side"; break;
  }
  return s;
}

}  // namespace

Command add_orient(CLI::App& root) {
  auto* app = root.add_subcommand(
      "orient", "Orient the 2D cells consistently, each closed component with positive enclosed volume (exact)");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto opts = std::make_shared<io::WriteOptions>();
  auto quiet = std::make_shared<bool>(false);
  app->add_option("IN", *in, "Input mesh (its 2D cells are oriented; 3D and 1D cells are kept as they are)")
      ->required();
  app->add_option("OUT", *out, "Output mesh (.vtk .vtu .msh .mesh .e .exo .cgns .ele .off .obj .stl .ply)")
      ->required();
  app->add_flag("--binary", opts->binary, "Write binary where the format allows (VTK, VTU, MSH, STL, PLY)");
  app->add_option("--msh-version", opts->msh_version, "MSH version to write")
      ->check(CLI::IsMember({"4.1", "2.2"}))
      ->default_val("4.1");
  app->add_flag("--quiet", *quiet, "Print only what could not be done");
  app->footer(
      "Exit 0 written (open or unbalanced components are made consistent and reported); 1 a component could not be "
      "oriented (non-orientable, or zero enclosed volume): named, nothing written; 2 bad input (unreadable, no 2D "
      "cell); 3 usage (OUT's format or folder, checked before IN is read).");
  return {app, [in, out, opts, quiet]() {
            validate_output(*out);
            const MeshArrays mesh = read_input(*in);
            const OrientResult r = orient_surface(mesh);
            if (r.components.empty()) throw InputError(*in + ": has no 2D cells to orient");
            std::size_t cells = 0;
            for (const auto& c : r.components) cells += c.cells;
            const bool ok = r.ok();
            if (!*quiet || !ok)
              fmt::print("orient: {}: {} component(s), {} 2D cells, {} reversed{}\n", *in, r.components.size(), cells,
                         r.reversed, ok ? "" : ": FAILED, nothing written");
            for (std::size_t i = 0; i < r.components.size(); ++i) {
              const OrientComponent& c = r.components[i];
              const bool bad = c.kind == OrientComponent::Kind::non_orientable ||
                               c.kind == OrientComponent::Kind::zero_volume;
              if (bad || (!*quiet && (c.kind != OrientComponent::Kind::closed || c.reversed > 0)))
                fmt::print("  {}\n", describe(mesh, i, c));
            }
            if (!ok) return static_cast<int>(ExitCode::check_failed);
            io::write_mesh(*out, r.mesh, *opts);
            return 0;
          }};
}

}  // namespace nhmd::cli
