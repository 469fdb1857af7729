#include "run.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>

#include "io/file_util.hpp"
#include "mesh/error.hpp"

namespace nhmd::corpus {

namespace fs = std::filesystem;

void run_provenance(const CaseRow& row, const std::string& nhmd_bin, const fs::path& dir) {
  if (row.provenance.rfind("nhmd generate ", 0) != 0)
    throw InputError(fmt::format("case {}: provenance is not an nhmd generate command", row.id));
  fs::create_directories(dir);
  const std::string cmd = fmt::format("cd '{}' && '{}' {} > /dev/null", dir.string(), nhmd_bin, row.provenance.substr(5));
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error(fmt::format("case {}: command failed: {}", row.id, cmd));
}

InsertRun run_insert(const std::string& nhmd_bin, const std::string& target, const std::string& tool,
                     const fs::path& dir, const std::string& extra_args) {
  fs::create_directories(dir);
  InsertRun r;
  r.dir = dir;
  // An Exodus target gets an Exodus output (its blocks and side sets written back); every other
  // row writes legacy VTK.
  const std::string out_name = io::extension_of(target) == "exo" ? "out.exo" : "out.vtk";
  r.out = dir / out_name;
  r.report = dir / "report.json";
  const std::string cmd =
      fmt::format("'{}' insert '{}' '{}' -o '{}' --report '{}' --quiet{} > '{}' 2> '{}'", nhmd_bin, target, tool,
                  r.out.string(), r.report.string(), extra_args, (dir / "stdout").string(), (dir / "stderr").string());
  const int st = std::system(cmd.c_str());
  r.exit_code = st == -1 ? -1 : WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  r.stderr_text = io::read_file_bytes((dir / "stderr").string());
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n != out_name && n != "report.json" && n != "stdout" && n != "stderr") r.stray.push_back(n);
  }
  return r;
}

CheckRun run_check(const std::string& nhmd_bin, const std::string& file, const fs::path& dir, const std::string& tag,
                   const std::string& extra_args) {
  fs::create_directories(dir);
  const fs::path out = dir / (tag + ".out");
  const std::string cmd = fmt::format("'{}' check '{}'{} > '{}' 2>&1", nhmd_bin, file, extra_args, out.string());
  const int st = std::system(cmd.c_str());
  return {st == -1 ? -1 : WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st), io::read_file_bytes(out.string())};
}

}  // namespace nhmd::corpus
