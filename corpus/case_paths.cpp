#include "case_paths.hpp"

#include "mesh/error.hpp"

namespace nhmd::corpus {

std::string resolve(const std::string& f, const CasePaths& paths) {
  namespace fs = std::filesystem;
  if (f.rfind("cases/", 0) == 0 || f.rfind("regressions/", 0) == 0 || f.rfind("gmsh/", 0) == 0) return (fs::path(paths.corpus) / f).string();
  if (f.rfind("gen/", 0) == 0) return (paths.generated / f.substr(4)).string();
  if (f.rfind("data/", 0) == 0) return (fs::path(paths.data) / f.substr(5)).string();
  throw InputError("manifest file '" + f + "' must start with cases/, regressions/, gmsh/, gen/ or data/");
}

}  // namespace nhmd::corpus
