// nhmd_corpus_case: checks one corpus case (one row of corpus/manifest or of
// corpus/regressions/manifest) and exits 0 if it passes.
//   nhmd_corpus_case --corpus DIR --data DIR --nhmd BINARY ID
// (--data: the repository's data/ folder, where rows' data/... files live)
// A case passes when its files exist (gen/ files are made twice by the provenance command and
// must be byte-identical), read back, pass the reference oracles (when built) and our own
// validity checks, the tool is closed exactly when the expectation says it must be, and the
// real `nhmd insert` does what the row's expect says. The jobs, one file each: manifest.*
// (parsing the rows), case_paths.* (where their file names point), run.* (running nhmd),
// judge.* (the verdicts; volume balances decided exactly by reference/volume.hpp). A `check`
// row (expect "check invalid=KIND ...", tool "-") has no insertion: `nhmd check` must judge its
// one mesh as the row says (judge_check_row()).
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "case_paths.hpp"
#include "generators/transform.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "judge.hpp"
#include "manifest.hpp"
#include "mesh/error.hpp"
#include "run.hpp"

namespace fs = std::filesystem;
using namespace nhmd;
using namespace nhmd::corpus;

int main(int argc, char** argv) {
  std::string corpus, data, nhmd_bin, id;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--corpus") corpus = next();
    else if (a == "--data") data = next();
    else if (a == "--nhmd") nhmd_bin = fs::absolute(next()).string();
    else id = a;
  }
  try {
    if (corpus.empty() || data.empty() || nhmd_bin.empty() || id.empty())
      throw UsageError("usage: nhmd_corpus_case --corpus DIR --data DIR --nhmd BINARY ID");
    const CaseRow row = find_row(corpus, id);
    std::cout << "case " << row.id << " [" << row.labels << "]: " << row.expect << "\n";
    const fs::path scratch = fs::temp_directory_path() / fmt::format("nhmd-corpus-{}-{}", row.id, ::getpid());
    struct Cleanup {
      fs::path dir;
      ~Cleanup() {
        std::error_code ec;
        fs::remove_all(dir, ec);
      }
    } cleanup{scratch};
    const CasePaths paths{corpus, data, scratch / "a"};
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
    if (row.expect.rfind("check", 0) == 0) {  // a check row: one mesh, no insertion
      const std::string file = resolve(row.target, paths);
      const MeshArrays m = io::read_mesh(file);
      fail.check(m.num_cells() > 0, "file read back", fmt::format("{} cells", m.num_cells()));
      judge_check_row(fail, row, nhmd_bin, file, m, scratch / "check");
      std::cout << (fail.count == 0 ? "case passed\n" : fmt::format("case FAILED ({} checks)\n", fail.count));
      return fail.count == 0 ? 0 : 1;
    }
    const std::string target_path = resolve(row.target, paths), tool_path = resolve(row.tool, paths);
    const MeshArrays target = io::read_mesh(target_path);
    const MeshArrays tool = io::read_mesh(tool_path);
    fail.check(target.num_cells() > 0 && tool.num_cells() > 0, "files read back",
               fmt::format("target {} cells, tool {} cells", target.num_cells(), tool.num_cells()));
    judge_mesh(fail, "target", target);
    if (row.expects_error()) {
      if (row.expect.find("tool-not-closed") != std::string::npos)
        fail.check(!is_closed(tool), "tool is open, as the expected error says");
    } else {
      judge_mesh(fail, "tool", tool);
      fail.check(is_closed(tool), "tool is closed");
      const gen::Box3 tb = gen::bounding_box(tool), Tb = gen::bounding_box(target);
      if (row.expects("volume=target") || row.expects("volume=target-enclosed"))
        fail.check(box_inside(tb.lo, tb.hi, Tb.lo, Tb.hi), "tool's box inside the target's (volume expectation holds)");
      // A rotated target's bounding box is larger than the target: the test is then inconclusive.
      if (row.expects("volume=union") && row.provenance.find("--transform rotate") == std::string::npos)
        fail.check(!box_inside(tb.lo, tb.hi, Tb.lo, Tb.hi), "tool reaches outside the target's box");
    }
    const InsertRun run = run_insert(nhmd_bin, target_path, tool_path, scratch / "insert-1");
    judge_insertion(fail, row, CaseInputs{&target, &tool}, run,
                    [&] { return run_insert(nhmd_bin, target_path, tool_path, scratch / "insert-2", " --threads 2"); });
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
