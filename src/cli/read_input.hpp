// How the commands read their mesh files: with the options every reading command shares
// (--linear, io/high_order.hpp), saying on stderr what a reader changed, per file.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "io/mesh_io.hpp"

namespace nhmd::cli {

/// The process's read options, set by the flags add_read_options() declares.
[[nodiscard]] io::ReadOptions& read_options();

/// Declares --linear and --format on `app` (the root, and each command that reads a mesh).
void add_read_options(CLI::App& app);

/// io::read_mesh with read_options(); with --linear, prints "nhmd: FILE: --linear: N second-order
/// cells kept as their corners, M nodes dropped" on stderr when the file had second-order cells.
/// "-" is stdin (with --format), which can be read once: a second "-" is a UsageError.
[[nodiscard]] MeshArrays read_input(const std::string& path);

}  // namespace nhmd::cli
