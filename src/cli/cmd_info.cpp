// nhmd info FILE [--json]: what a mesh holds, computed on the NHMD structure.
#include <fmt/format.h>

#include <cstdio>
#include <iostream>

#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "cli/mesh_summary.hpp"
#include "io/mesh_io.hpp"

namespace nhmd::cli {

Command add_info(CLI::App& root) {
  auto* app = root.add_subcommand("info", "Print nodes, cells per type, dimension, bounding box, isolated nodes, "
                                          "boundary and non-manifold entities, and NHMD storage of a mesh");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  app->add_option("FILE", *file, "Mesh file (.vtk .vtu .msh .mesh .e .exo .cgns .ele .off .obj .stl .ply)")->required();
  app->add_flag("--json", *json, "Print one JSON object instead of text");
  return {app, [file, json]() {
            const MeshArrays mesh = read_input(*file);
            const MeshSummary s = summarize(mesh);
            if (*json) std::cout << to_json(s).dump(2) << "\n";
            else std::cout << to_text(s, *file);
            return 0;
          }};
}

}  // namespace nhmd::cli
