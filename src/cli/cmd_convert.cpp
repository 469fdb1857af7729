// nhmd convert IN OUT: rewrite a mesh in another format (formats chosen by extension; --format
// for a name without one and for '-', stdin as IN and stdout as OUT).
#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "cli/write_options.hpp"
#include "io/mesh_io.hpp"

namespace nhmd::cli {

Command add_convert(CLI::App& root) {
  auto* app = root.add_subcommand("convert", "Convert a mesh between formats, chosen by file extension");
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto opts = std::make_shared<io::WriteOptions>();
  app->add_option("IN", *in, "Input mesh ('-': stdin, with --format)")->required();
  app->add_option("OUT", *out,
                  "Output mesh (.vtk .vtu .msh .mesh .e .exo .cgns .ele .off .obj .stl .ply; '-': stdout, with --format)")
      ->required();
  app->add_flag("--binary", opts->binary, "Write binary where the format allows (VTK, VTU, MSH, STL, PLY)");
  auto* version = app->add_option("--msh-version", opts->msh_version, "MSH version to write (MSH output only)")
                      ->check(CLI::IsMember({"4.1", "2.2"}))
                      ->default_val("4.1");
  return {app, [in, out, opts, version]() {
            io::WriteOptions w = *opts;
            w.format = read_options().format;  // for an OUT without a known extension, and '-'
            // Options the output format ignores are refused before anything is read.
            require_binary_form(w.binary, {*out}, "convert", w);
            require_msh_output(version->count() > 0, *out, "convert", w);
            const MeshArrays mesh = read_input(*in);
            io::write_mesh(*out, mesh, w);
            return 0;
          }};
}

}  // namespace nhmd::cli
