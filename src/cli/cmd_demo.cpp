// nhmd demo: the main job on a built-in example. Until insertion lands it builds a generated
// hybrid mesh and shows what `nhmd info` says of it.
#include <iostream>

#include "cli/command.hpp"
#include "cli/mesh_summary.hpp"
#include "generators/box.hpp"
#include "io/mesh_io.hpp"

namespace nhmd::cli {

Command add_demo(CLI::App& root) {
  auto* app = root.add_subcommand("demo", "Run the main job on a built-in example and print what it did");
  auto out = std::make_shared<std::string>();
  app->add_option("-o,--output", *out, "Also write the example mesh to this file");
  return {app, [out]() {
            const MeshArrays mesh = gen::hex_box({{0, 0, 0}, {1, 1, 1}, {8, 8, 8}});
            if (!out->empty()) io::write_mesh(*out, mesh);
            std::cout << to_text(summarize(mesh), "demo: generated 8x8x8 hex box");
            return 0;
          }};
}

}  // namespace nhmd::cli
