#include "cli/write_options.hpp"

#include <fmt/format.h>

#include "mesh/error.hpp"

namespace nhmd::cli {

void require_binary_form(bool binary, const std::vector<std::string>& outputs, std::string_view command,
                         const io::WriteOptions& options) {
  if (!binary) return;
  for (const std::string& out : outputs) {
    if (out.empty()) continue;
    const std::string format = io::write_format(out, options);
    if (!io::has_binary_form(format))
      throw UsageError(fmt::format("{}: --binary does not apply to {}: the {} format has no binary form (binary: vtk "
                                   "vtu msh stl ply)",
                                   command, out == "-" ? std::string("'-' (stdout)") : out, format));
  }
}

void require_msh_output(bool given, const std::string& output, std::string_view command,
                        const io::WriteOptions& options) {
  if (!given) return;
  const std::string format = io::write_format(output, options);
  if (format != "msh")
    throw UsageError(fmt::format("{}: --msh-version applies to MSH output only; {} is written as {}", command,
                                 output == "-" ? std::string("'-' (stdout)") : output, format));
}

}  // namespace nhmd::cli
