// nhmd section MESH -o OUT.png [--axis x|y|z] [--at V] [--field NAME]: a PNG picture of the
// mesh's 3D cells cut by an axis-aligned plane, coloured by an integer cell field
// (render/section_picture.hpp), as the paper's figures show an insertion.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "render/png.hpp"
#include "render/section_picture.hpp"

namespace nhmd::cli {

Command add_section(CLI::App& root) {
  auto* app = root.add_subcommand(
      "section", "Write a PNG picture of a volume mesh cut by an axis-aligned plane, cells coloured by a cell field "
                 "(default \"origin\": tool, kept target, modified target, filler)");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto axis = std::make_shared<std::string>("z");
  auto at = std::make_shared<double>(0.0);
  auto field = std::make_shared<std::string>();
  app->add_option("MESH", *file, "Mesh file (.vtk .vtu .msh .mesh .e .exo .cgns)")->required();
  app->add_option("-o,--output", *out, "The picture (.png), 800 x 800 pixels")->required();
  app->add_option("--axis", *axis, "Normal of the plane")->check(CLI::IsMember({"x", "y", "z"}))->default_val("z");
  auto* at_opt = app->add_option("--at", *at, "Offset of the plane along the axis (default: the middle of the mesh)");
  app->add_option("--field", *field,
                  fmt::format("Integer cell array that colours the cells, or '{}' (default: origin; cell type where "
                              "the mesh has no origin array)",
                              render::cell_type_field));
  return {app, [=]() {
            if (io::extension_of(*out) != "png") throw UsageError(fmt::format("section: the output '{}' must end in .png", *out));
            const MeshArrays mesh = read_input(*file);
            render::SectionOptions o;
            o.axis = *axis == "x" ? 0 : *axis == "y" ? 1 : 2;
            if (at_opt->count() > 0) o.at = *at;
            if (!field->empty()) {
              o.field = *field;
            } else if (!mesh.cell_data.contains("origin")) {
              o.field = render::cell_type_field;
              std::cerr << fmt::format("nhmd section: {} has no cell array 'origin': colouring by cell type\n", *file);
            }
            render::SectionPicture pic;
            try {
              pic = render::render_section(mesh, o);
            } catch (const UsageError& e) {
              throw UsageError(fmt::format("{}: {}", *file, e.what()));
            }
            render::write_png(*out, pic.image);
            std::cout << fmt::format("{}: {} = {}, {} cells cut, coloured by {}\n", *out, *axis, pic.plane.at,
                                     pic.cells_cut, pic.field);
            return 0;
          }};
}

}  // namespace nhmd::cli
