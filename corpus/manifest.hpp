// The corpus manifests (corpus/manifest, corpus/regressions/manifest): one row per case,
// seven '|'-separated fields (corpus/README.md): id | category | target | tool | expect |
// labels | provenance. Parsing only: where the files are is case_paths.hpp, running them
// run.hpp, judging the result judge.hpp.
#pragma once
#include <string>
#include <vector>

namespace nhmd::corpus {

struct CaseRow {
  std::string id, category, target, tool, expect, labels, provenance;
  /// "error exit=N ...": the insertion must fail with exit code N.
  [[nodiscard]] bool expects_error() const;
  [[nodiscard]] bool has_label(const std::string& l) const;
  /// True if `word` is one of the words of expect.
  [[nodiscard]] bool expects(const std::string& word) const;
  /// The words of expect after the first ("ok" or "error").
  [[nodiscard]] std::vector<std::string> properties() const;
};

/// The properties a row may list after "ok" (corpus/README.md).
[[nodiscard]] const std::vector<std::string>& known_properties();

/// The row `id` of corpus/manifest or corpus/regressions/manifest under `corpus`. Throws
/// InputError naming the file and line for a malformed row, or the id if no row has it.
[[nodiscard]] CaseRow find_row(const std::string& corpus, const std::string& id);

}  // namespace nhmd::corpus
