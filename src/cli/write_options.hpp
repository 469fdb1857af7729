// Write options that do not apply to the output format are usage errors, not silence
// (README "Exit codes": 3): --binary where the format has no binary form, --msh-version where
// the output is not MSH.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "io/mesh_io.hpp"

namespace nhmd::cli {

/// Throws UsageError naming `command` and the first of `outputs` (empty names are skipped)
/// whose format (io::write_format) has no binary form, when `binary` is set.
void require_binary_form(bool binary, const std::vector<std::string>& outputs, std::string_view command,
                         const io::WriteOptions& options = {});

/// Throws UsageError when --msh-version was given (`given`) and `output` is not written as MSH.
void require_msh_output(bool given, const std::string& output, std::string_view command,
                        const io::WriteOptions& options);

}  // namespace nhmd::cli
