// What `nhmd check` writes (its text, --json, --violations): every output checked before any
// mesh is read, and the exit code once they are written, in the order of precedence of the
// README's "Exit codes" (a failed check's 1 is never replaced by an output error).
#pragma once
#include <functional>
#include <iosfwd>
#include <string>

#include "io/vtk_annotated.hpp"

namespace nhmd::cli {

struct CheckOutputs {
  std::string json;        // "" none, "-" standard output
  std::string violations;  // "" none, else a .vtu or .vtk file
  /// With `--json -` the JSON owns stdout and the human text goes to stderr.
  [[nodiscard]] bool json_to_stdout() const { return json == "-"; }
};

/// UsageError (exit 3) unless every output can be written, before any work: --violations ends
/// in .vtu or .vtk and is not "-"; each file's folder exists and takes a new file (probed: a file
/// is made there and removed), the path is not a folder; --json and --violations differ.
void validate_check_outputs(const CheckOutputs& o);

/// Writes the text (stdout, or stderr with --json -), the JSON and the violations mesh, each
/// attempted even where an earlier one failed, and returns the exit code: 1 if the check failed
/// (an output error is printed on stderr and does not change it); else 2 if an output could not
/// be written (named on stderr); else 0.
[[nodiscard]] int finish_check(const CheckOutputs& o, bool passed, const std::string& text,
                               const std::function<std::string()>& json,
                               const std::function<io::AnnotatedVtk()>& violations);

}  // namespace nhmd::cli
