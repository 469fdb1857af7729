// Where a manifest's file names point: the one place that knows the corpus folder, the
// repository's data folder (--data) and the scratch folder of generated files. A file name
// starts with cases/, regressions/ or gmsh/ (in the corpus; gmsh/: made by Gmsh from the .geo
// files there, corpus/gmsh/regenerate.sh), gen/ (made by the row's provenance
// command in the scratch folder) or data/ (the repository's data/ folder).
#pragma once
#include <filesystem>
#include <string>

namespace nhmd::corpus {

struct CasePaths {
  std::string corpus;                // corpus/ of the source tree
  std::string data;                  // --data: the folder that data/ names point into
  std::filesystem::path generated;   // where gen/ files are made (scratch/a)
};

/// The path of manifest file name `f`. Throws InputError for any other prefix.
[[nodiscard]] std::string resolve(const std::string& f, const CasePaths& paths);

}  // namespace nhmd::corpus
