// nhmd_corpus_case: checks one corpus case (one manifest row) and exits 0 if it passes.
//   nhmd_corpus_case --corpus DIR --shared DIR --nhmd BINARY ID
// Today a case passes when its files exist (gen/ files are made twice by the provenance
// command and must be byte-identical), read back, pass the reference oracles (when built) and
// our own validity checks, and the tool is closed exactly when the expectation says it must
// be. The insertion itself is to be checked in check_insertion() below, case by case.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "generators/transform.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "tests/generators/mesh_checks.hpp"
#if defined(NHMD_HAVE_REFERENCE)
#include "reference/check.hpp"
#endif

namespace fs = std::filesystem;
using namespace nhmd;

namespace {

struct CaseRow {
  std::string id, category, target, tool, expect, labels, provenance;
  [[nodiscard]] bool expects_error() const { return expect.rfind("error", 0) == 0; }
  [[nodiscard]] bool expects(const std::string& word) const {
    std::istringstream s(expect);
    for (std::string w; s >> w;)
      if (w == word) return true;
    return false;
  }
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

CaseRow find_row(const std::string& manifest, const std::string& id) {
  std::ifstream in(manifest);
  if (!in) throw InputError(manifest + ": cannot open");
  std::string line;
  for (std::uint64_t n = 1; std::getline(in, line); ++n) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> f;
    for (std::size_t pos = 0;;) {
      const auto bar = line.find('|', pos);
      f.push_back(trim(line.substr(pos, bar == std::string::npos ? std::string::npos : bar - pos)));
      if (bar == std::string::npos) break;
      pos = bar + 1;
    }
    if (f.size() != 7) throw InputError(fmt::format("{}: {} fields, expected 7", at_line(manifest, n), f.size()));
    if (f[0] == id) return {f[0], f[1], f[2], f[3], f[4], f[5], f[6]};
  }
  throw InputError(fmt::format("{}: no case '{}'", manifest, id));
}

struct Failures {
  int count = 0;
  void check(bool ok, const std::string& what, const std::string& detail = "") {
    std::cout << (ok ? "PASS " : "FAIL ") << what << (detail.empty() ? "" : ": " + detail) << "\n";
    if (!ok) ++count;
  }
};

// Runs the provenance command in `dir` (created), with 'nhmd' the binary under test.
void run_provenance(const CaseRow& row, const std::string& nhmd_bin, const fs::path& dir) {
  if (row.provenance.rfind("nhmd generate ", 0) != 0)
    throw InputError(fmt::format("case {}: provenance is not an nhmd generate command", row.id));
  fs::create_directories(dir);
  const std::string cmd = fmt::format("cd '{}' && '{}' {} > /dev/null", dir.string(), nhmd_bin, row.provenance.substr(5));
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error(fmt::format("case {}: command failed: {}", row.id, cmd));
}

// Where a manifest file name points; gen/ files come from the scratch folder.
std::string resolve(const std::string& f, const std::string& corpus, const std::string& shared, const fs::path& scratch) {
  if (f.rfind("cases/", 0) == 0 || f.rfind("regressions/", 0) == 0) return (fs::path(corpus) / f).string();
  if (f.rfind("gen/", 0) == 0) return (scratch / "a" / f.substr(4)).string();
  if (f.rfind("shared/", 0) == 0) return (fs::path(shared) / f.substr(7)).string();
  throw InputError("manifest file '" + f + "' must start with cases/, regressions/, gen/ or shared/");
}

// The mesh checks of today: the reference oracles (when built) and our own.
void check_mesh(Failures& fail, const std::string& role, const MeshArrays& m) {
#if defined(NHMD_HAVE_REFERENCE)
  const ref::CheckReport r = ref::check_mesh(m);
  fail.check(r.passed(), role + ": reference oracles", r.passed() ? "" : ref::summary_text(r));
#else
  std::cout << "NOTE " << role << ": reference oracles not built (NHMD_BUILD_REFERENCE=OFF)\n";
#endif
  using namespace nhmd::gen_test;
  if (m.dimension() == 3) {
    fail.check(check_positive_cells(m).empty(), role + ": positive cells", check_positive_cells(m));
    fail.check(check_conforming_volume(m).empty(), role + ": conforming faces", check_conforming_volume(m));
  } else if (m.dimension() == 2) {
    fail.check(check_surface(m, 4).empty(), role + ": surface edges consistent", check_surface(m, 4));
  }
}

bool is_closed(const MeshArrays& m) {
  using namespace nhmd::gen_test;
  return m.dimension() == 3 ? check_closed_boundary(m).empty() : check_closed_shell(m).empty();
}

bool box_inside(const gen::Box3& in, const gen::Box3& out) {
  for (int a = 0; a < 3; ++a)
    if (in.lo[a] < out.lo[a] || in.hi[a] > out.hi[a]) return false;
  return true;
}

// Hook for the insertion checks: run `nhmd insert` on the case and check row.expect with the
// insertion oracle (ref::check_insertion_output), or the documented error exit code.
void check_insertion(Failures&, const CaseRow& row) {
  std::cout << "NOTE insertion not checked yet for " << row.id << " (expect: " << row.expect << ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string corpus, shared, nhmd_bin, id;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--corpus") corpus = next();
    else if (a == "--shared") shared = next();
    else if (a == "--nhmd") nhmd_bin = fs::absolute(next()).string();
    else id = a;
  }
  try {
    if (corpus.empty() || shared.empty() || nhmd_bin.empty() || id.empty())
      throw UsageError("usage: nhmd_corpus_case --corpus DIR --shared DIR --nhmd BINARY ID");
    const CaseRow row = find_row(corpus + "/manifest", id);
    std::cout << "case " << row.id << " [" << row.labels << "]: " << row.expect << "\n";
    const fs::path scratch = fs::temp_directory_path() / fmt::format("nhmd-corpus-{}-{}", row.id, ::getpid());
    struct Cleanup {
      fs::path dir;
      ~Cleanup() {
        std::error_code ec;
        fs::remove_all(dir, ec);
      }
    } cleanup{scratch};
    Failures fail;
    const bool generated = row.target.rfind("gen/", 0) == 0 || row.tool.rfind("gen/", 0) == 0;
    if (generated) {
      run_provenance(row, nhmd_bin, scratch / "a");
      run_provenance(row, nhmd_bin, scratch / "b");
      for (const std::string& f : {row.target, row.tool})
        if (f.rfind("gen/", 0) == 0) {
          const std::string name = f.substr(4);
          const bool same = io::read_file_bytes((scratch / "a" / name).string()) == io::read_file_bytes((scratch / "b" / name).string());
          fail.check(same, "same command, same bytes: " + name);
        }
    }
    const MeshArrays target = io::read_mesh(resolve(row.target, corpus, shared, scratch));
    const MeshArrays tool = io::read_mesh(resolve(row.tool, corpus, shared, scratch));
    fail.check(target.num_cells() > 0 && tool.num_cells() > 0, "files read back",
               fmt::format("target {} cells, tool {} cells", target.num_cells(), tool.num_cells()));
    check_mesh(fail, "target", target);
    if (row.expects_error()) {
      if (row.expect.find("tool-not-closed") != std::string::npos)
        fail.check(!is_closed(tool), "tool is open, as the expected error says");
    } else {
      check_mesh(fail, "tool", tool);
      fail.check(is_closed(tool), "tool is closed");
      const gen::Box3 tb = gen::bounding_box(tool), Tb = gen::bounding_box(target);
      if (row.expects("volume=target") || row.expects("volume=target-enclosed"))
        fail.check(box_inside(tb, Tb), "tool's box inside the target's (volume expectation holds)");
      // A rotated target's bounding box is larger than the target: the test is then inconclusive.
      if (row.expects("volume=union") && row.provenance.find("--transform rotate") == std::string::npos)
        fail.check(!box_inside(tb, Tb), "tool reaches outside the target's box");
    }
    check_insertion(fail, row);
    std::cout << (fail.count == 0 ? "case passed\n" : fmt::format("case FAILED ({} checks)\n", fail.count));
    return fail.count == 0 ? 0 : 1;
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "nhmd_corpus_case: " << e.what() << "\n";
    return 2;
  }
}
