// gzip-compressed files (issue 18): FILE.msh.gz, .vtk.gz, .vtu.gz, .off.gz ... made by the gzip
// program from files of the repository read as the plain files (also several gzip members, as
// `cat a.gz b.gz` makes); the bomb guard, corrupt, truncated and trailing data refused naming
// the file and the byte; formats read through a library (.e, .cgns) and TetGen sets refused.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>

#include "io/io_test_util.hpp"
#include "io/mesh_io.hpp"
#include "io/zlib_util.hpp"
#include "mesh/error.hpp"

namespace nhmd::test {
namespace {

std::string repo_file(const std::string& rel) { return std::string(NHMD_SOURCE_DIR) + "/" + rel; }

// gzip -n (no name or time stamp: the same bytes each run) of `src` into `dst`.
void gzip_to(const std::string& src, const std::string& dst) {
  const auto r = run_command(fmt::format("gzip -n -c {} > {} 2>&1", shell_quote(src), shell_quote(dst)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

std::string error_of(const std::string& path) {
  try {
    (void)io::read_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Gzip, CompressedFilesReadAsThePlainOnes) {
  const TempDir tmp;
  for (const char* rel : {"data/second-order/hybrid-o1.msh", "data/second-order/hybrid-o2i-41b.msh",
                          "data/second-order/nopyr-o1.vtk", "data/second-order/nopyr-o2.vtu", "data/surfaces/cube.off",
                          "data/surfaces/sphere-standin.obj"}) {
    SCOPED_TRACE(rel);
    const std::string plain = repo_file(rel);
    const std::string gz = tmp.file(std::filesystem::path(rel).filename().string() + ".gz");
    gzip_to(plain, gz);
    const io::ReadOptions linear{.linear = true};
    MeshArrays a, b;
    ASSERT_NO_THROW(a = io::read_mesh(plain, linear));
    ASSERT_NO_THROW(b = io::read_mesh(gz, linear));
    EXPECT_TRUE(same_mesh(a, b));
    EXPECT_EQ(a.point_data.size(), b.point_data.size());
    EXPECT_EQ(a.physical_names, b.physical_names);
  }
}

TEST(Gzip, SeveralMembersAreOneFile) {
  const TempDir tmp;
  const std::string plain = repo_file("data/second-order/hybrid-o1.msh");
  const std::string text = read_text_file(plain);
  const std::size_t half = text.size() / 2;
  write_text_file(tmp.file("a"), text.substr(0, half));
  write_text_file(tmp.file("b"), text.substr(half));
  gzip_to(tmp.file("a"), tmp.file("a.gz"));
  gzip_to(tmp.file("b"), tmp.file("b.gz"));
  ASSERT_EQ(run_command(fmt::format("cat {} {} > {}", shell_quote(tmp.file("a.gz")), shell_quote(tmp.file("b.gz")),
                                    shell_quote(tmp.file("two.msh.gz"))))
                .exit_code,
            0);
  EXPECT_TRUE(same_mesh(io::read_mesh(tmp.file("two.msh.gz")), io::read_mesh(plain)));
}

TEST(Gzip, BadDataIsRefusedNamingTheFileAndTheByte) {
  const TempDir tmp;
  const std::string gz = tmp.file("m.msh.gz");
  gzip_to(repo_file("data/second-order/hybrid-o2.msh"), gz);
  const std::string good = read_text_file(gz);
  // Truncated: the stream does not end.
  write_text_file(tmp.file("cut.msh.gz"), good.substr(0, good.size() / 2));
  std::string e = error_of(tmp.file("cut.msh.gz"));
  EXPECT_NE(e.find(tmp.file("cut.msh.gz") + ": byte "), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  // Corrupt deflate data (bytes overwritten after the 10-byte header).
  std::string bad = good;
  for (std::size_t i = 20; i < 60; ++i) bad[i] = static_cast<char>(0xff);
  write_text_file(tmp.file("bad.msh.gz"), bad);
  e = error_of(tmp.file("bad.msh.gz"));
  EXPECT_NE(e.find(tmp.file("bad.msh.gz") + ": byte "), std::string::npos) << e;
  EXPECT_NE(e.find("corrupt gzip data"), std::string::npos) << e;
  // Trailing bytes that are no gzip member.
  write_text_file(tmp.file("tail.msh.gz"), good + "junk");
  e = error_of(tmp.file("tail.msh.gz"));
  EXPECT_NE(e.find(fmt::format("{}: byte {}: 4 bytes after the gzip data", tmp.file("tail.msh.gz"), good.size())),
            std::string::npos)
      << e;
  // Not gzip at all.
  write_text_file(tmp.file("plain.msh.gz"), read_text_file(repo_file("data/second-order/hybrid-o1.msh")));
  e = error_of(tmp.file("plain.msh.gz"));
  EXPECT_NE(e.find("not gzip data"), std::string::npos) << e;
}

TEST(Gzip, TheRatioGuardStopsInflatingPastItsBound) {
  // 4 MiB of zeros deflate to about 4 KiB: past a ratio of 10, refused before it is all inflated.
  const std::string zeros(4u << 20, '\0');
  const TempDir tmp;
  write_text_file(tmp.file("zeros"), zeros);
  gzip_to(tmp.file("zeros"), tmp.file("zeros.gz"));
  const std::string gz = read_text_file(tmp.file("zeros.gz"));
  ASSERT_LT(gz.size() * 100, zeros.size());
  try {
    (void)io::gunzip(gz, "zeros.gz", 10);
    FAIL() << "inflated past the guard";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zeros.gz: inflates to more than"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("decompression bomb"), std::string::npos) << e.what();
  }
  EXPECT_EQ(io::gunzip(gz, "zeros.gz"), zeros);  // the default guard (deflate's own limit) lets it through
}

TEST(Gzip, FormatsReadThroughALibraryAreRefused) {
  const TempDir tmp;
  gzip_to(repo_file("data/exodus/hex-box.exo"), tmp.file("x.exo.gz"));
  const std::string e = error_of(tmp.file("x.exo.gz"));
  EXPECT_NE(e.find("gzip-compressed '.exo' is not read"), std::string::npos) << e;
}

TEST(GzipCli, InfoReadsACompressedMshWithLinear) {
  const TempDir tmp;
  gzip_to(repo_file("data/second-order/hybrid-o2.msh"), tmp.file("h.msh.gz"));
  const auto r = run_command(fmt::format("{} --linear info {} 2>&1", NHMD_CLI, shell_quote(tmp.file("h.msh.gz"))));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("255 nodes dropped"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace nhmd::test
