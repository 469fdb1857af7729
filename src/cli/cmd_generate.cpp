// nhmd generate KIND [options] --seed N -o FILE [--tool-output FILE]: seeded, deterministic
// meshes from the generator catalogue (generators/catalog.hpp). Case kinds write a target
// (-o) and a tool (--tool-output). The same command and seed always give the same bytes.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "cli/write_options.hpp"
#include "generators/catalog.hpp"
#include "generators/transform.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::cli {
namespace {

struct GenerateArgs {
  std::string kind, output, tool_output, fit;
  double margin = 0.25;
  bool list = false, binary = false;
  gen::Params params;
  std::vector<double> lo, hi, center;
  std::vector<int> cells;
  std::vector<std::string> case_params;
  double jitter = 0, radius = 0, inner_radius = 0, length = 0;
  int split = 0, axis = 0, subdivisions = 0, block = 0, rings = 0, layers = 0, around = 0, spacing = 0;
};

std::string_view role_name(gen::Role r) {
  switch (r) {
    case gen::Role::target: return "target";
    case gen::Role::tool: return "tool";
    default: return "case";
  }
}

std::string_view insert_note(const gen::Kind& k) {
  if (k.role != gen::Role::insertion_case) return "";
  return k.insert == gen::InsertSupport::yes ? "yes"
                                             : "part 3 (issue 14): the tool meets or nears the target's boundary, or a "
                                               "region is narrow; refused (exit 3) or reported (exit 1), nothing written";
}

void print_kinds() {
  for (const gen::Kind& k : gen::all_kinds()) {
    std::cout << fmt::format("{:<24} {:<7} {}\n{:33}options: {}\n", k.name, role_name(k.role), k.summary, "",
                             k.options.empty() ? "(none)" : k.options);
    if (k.role == gen::Role::insertion_case) std::cout << fmt::format("{:33}nhmd insert: {}\n", "", insert_note(k));
  }
  std::cout << "\nEvery kind also takes --seed, --transform, --binary and -o (cases: --tool-output); kinds with\n"
               "--lo/--hi take --fit FILE [--margin F] instead. Any other option is refused for a kind.\n";
}

// An option the kind does not read is a usage error, not silence (the lists are exact:
// tests/generators/catalog_options_test.cpp).
void require_read(const gen::Kind& kind, const CLI::App& app, bool fit, bool margin) {
  const std::vector<std::string_view> reads = gen::option_names(kind);
  auto reads_it = [&](std::string_view o) { return std::find(reads.begin(), reads.end(), o) != reads.end(); };
  const std::string list = kind.options.empty() ? std::string("none") : std::string(kind.options);
  for (std::string_view o : gen::shape_options())
    if (app.count(std::string(o)) > 0 && !reads_it(o))
      throw UsageError(fmt::format("generate {}: {} does not apply to this kind (its options: {}; nhmd generate --list)",
                                   kind.name, o, list));
  if (fit && !reads_it("--lo"))
    throw UsageError(fmt::format("generate {}: --fit does not apply: the kind has no --lo/--hi box (its options: {})",
                                 kind.name, list));
  if (margin && !fit) throw UsageError(fmt::format("generate {}: --margin applies only with --fit", kind.name));
}

std::array<double, 3> triple(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

Command add_generate(CLI::App& root) {
  auto* app = root.add_subcommand("generate", "Generate a seeded target, tool or insertion case (see --list)");
  auto a = std::make_shared<GenerateArgs>();
  app->add_option("KIND", a->kind, "What to generate (nhmd generate --list shows every kind)");
  app->add_flag("--list", a->list, "List the kinds with the options each reads, and exit");
  app->add_option("-o,--output", a->output, "Output mesh (the target, for case kinds); format by extension");
  app->add_option("--tool-output", a->tool_output, "Case kinds: where to write the tool mesh");
  app->add_option("--seed", a->params.seed, "Seed of every random choice (default 1)");
  app->add_flag("--binary", a->binary, "Write binary where the format allows");
  app->add_option("--transform", a->params.transform, "Applied to every mesh: none, rotate or translate (seeded)")
      ->check(CLI::IsMember({"none", "rotate", "translate"}));
  auto* o_lo = app->add_option("--lo", a->lo, "Box corner x y z")->expected(3);
  auto* o_hi = app->add_option("--hi", a->hi, "Box corner x y z")->expected(3);
  app->add_option("--fit", a->fit, "Box kinds: set --lo/--hi to this mesh's bounding box grown by --margin");
  auto* o_margin = app->add_option("--margin", a->margin, "With --fit: growth on each side, as a fraction of the extent (0.25)");
  auto* o_cells = app->add_option("--cells", a->cells, "Cells per axis nx ny nz (quad-hull: along around 0)")->expected(3);
  auto* o_center = app->add_option("--center", a->center, "Centre (ball, shell), base centre (cylinder, cone) or nose x y z")->expected(3);
  auto* o_jitter = app->add_option("--jitter", a->jitter, "Interior node jitter as a fraction of a cell, <= 0.1");
  auto* o_split = app->add_option("--split", a->split, "tet-box: 5 or 6 tets per hex");
  auto* o_radius = app->add_option("--radius", a->radius, "Radius (torus: major radius)");
  auto* o_inner = app->add_option("--inner-radius", a->inner_radius, "Tube inner radius, torus tube radius");
  auto* o_length = app->add_option("--length", a->length, "Length along the axis (cone: height)");
  auto* o_axis = app->add_option("--axis", a->axis, "Axis 0, 1 or 2 (x, y, z)");
  auto* o_sub = app->add_option("--subdivisions", a->subdivisions, "Sphere subdivisions (20*4^s triangles)");
  auto* o_block = app->add_option("--block", a->block, "O-grid central square: cells per side");
  auto* o_rings = app->add_option("--rings", a->rings, "Radial cell layers (torus: segments around the tube)");
  auto* o_layers = app->add_option("--layers", a->layers, "Cell layers along the axis");
  auto* o_around = app->add_option("--around", a->around, "Segments around (tube, torus, cone, submarine)");
  auto* o_spacing = app->add_option("--spacing", a->spacing, "line-network: keep every N-th grid line");
  app->add_option("--param", a->case_params, "KEY=VALUE words of kinds with parameters of their own (volume-case; see --list)");
  return {app, [=]() {
            if (a->list) {
              print_kinds();
              return 0;
            }
            const gen::Kind* kind = gen::find_kind(a->kind);
            if (a->kind.empty()) throw UsageError("generate: KIND is required (nhmd generate --list)");
            if (!kind) throw UsageError(fmt::format("generate: unknown kind '{}' (nhmd generate --list)", a->kind));
            if (a->output.empty()) throw UsageError("generate: -o FILE is required");
            require_read(*kind, *app, !a->fit.empty(), o_margin->count() > 0);
            require_binary_form(a->binary, {a->output, a->tool_output}, "generate");
            const bool is_case = kind->role == gen::Role::insertion_case;
            if (is_case && a->tool_output.empty())
              throw UsageError(fmt::format("generate: {} is a case: give --tool-output FILE for its tool", a->kind));
            if (!is_case && !a->tool_output.empty())
              throw UsageError(fmt::format("generate: {} makes one mesh: --tool-output does not apply", a->kind));
            gen::Params& p = a->params;
            if (o_lo->count()) p.lo = triple(a->lo);
            if (o_hi->count()) p.hi = triple(a->hi);
            if (!a->fit.empty()) {
              if (o_lo->count() || o_hi->count()) throw UsageError("generate: --fit replaces --lo/--hi: give one or the other");
              if (!(a->margin >= 0)) throw UsageError("generate: --margin must be >= 0");
              const gen::Box3 b = gen::bounding_box(read_input(a->fit));
              std::array<double, 3> lo{}, hi{};
              for (int i = 0; i < 3; ++i) {
                const double grow = a->margin * std::max(b.hi[i] - b.lo[i], 1e-3);
                lo[i] = b.lo[i] - grow;
                hi[i] = b.hi[i] + grow;
              }
              p.lo = lo;
              p.hi = hi;
            }
            if (o_cells->count()) p.cells = std::array<int, 3>{a->cells[0], a->cells[1], a->cells[2]};
            if (o_center->count()) p.center = triple(a->center);
            if (o_jitter->count()) p.jitter = a->jitter;
            if (o_split->count()) p.split = a->split;
            if (o_radius->count()) p.radius = a->radius;
            if (o_inner->count()) p.inner_radius = a->inner_radius;
            if (o_length->count()) p.length = a->length;
            if (o_axis->count()) p.axis = a->axis;
            if (o_sub->count()) p.subdivisions = a->subdivisions;
            if (o_block->count()) p.block = a->block;
            if (o_rings->count()) p.rings = a->rings;
            if (o_layers->count()) p.layers = a->layers;
            if (o_around->count()) p.around = a->around;
            if (o_spacing->count()) p.spacing = a->spacing;
            for (const std::string& w : a->case_params) {
              const auto eq = w.find('=');
              if (eq == std::string::npos || eq == 0)
                throw UsageError(fmt::format("generate: --param {}: expected KEY=VALUE", w));
              if (!p.case_params.emplace(w.substr(0, eq), w.substr(eq + 1)).second)
                throw UsageError(fmt::format("generate: --param {}: {} given twice", w, w.substr(0, eq)));
            }
            gen::Generated g;
            try {
              g = gen::generate(*kind, p);
            } catch (const std::invalid_argument& e) {
              throw UsageError(fmt::format("generate {}: {}", a->kind, e.what()));
            }
            io::WriteOptions w;
            w.binary = a->binary;
            io::write_mesh(a->output, g.mesh, w);
            if (g.tool) io::write_mesh(a->tool_output, *g.tool, w);
            std::cout << fmt::format("generate {} seed {}: {} ({} nodes, {} cells)", a->kind, p.seed, a->output,
                                     g.mesh.num_points(), g.mesh.num_cells());
            if (g.tool)
              std::cout << fmt::format("; tool {} ({} nodes, {} cells)", a->tool_output, g.tool->num_points(),
                                       g.tool->num_cells());
            std::cout << "\n";
            return 0;
          }};
}

}  // namespace nhmd::cli
