// Usage errors name what is wrong and exit 3 with nothing written (README "Exit codes"): an
// unknown command, and options that would do nothing: a shape option the `generate` kind does
// not read, --binary or --msh-version where the output format takes none, `insert` options
// that the target's dimension or another option turns off. Each refusal is paired with the
// same command without the offending option, which works: the message is the option's fault.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "generators/catalog.hpp"
#include "support/files.hpp"

namespace nhmd {
namespace {

using test::run_command;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

test::CommandResult nhmd(const std::string& args) { return run_command(fmt::format("{} {} 2>&1", NHMD_CLI, args)); }

TEST(UsageErrors, UnknownCommandIsNamedWithTheCommands) {
  for (const std::string args : {"frobnicate", "--linear frobnicate x.vtk", "--format vtk frobnicate -"}) {
    const auto r = nhmd(args);
    EXPECT_EQ(r.exit_code, 3) << args << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("unknown command 'frobnicate'")) << args;
    EXPECT_THAT(r.output, HasSubstr("insert")) << args;  // the list of commands
    EXPECT_THAT(r.output, Not(HasSubstr("A subcommand is required"))) << args;
  }
  EXPECT_EQ(nhmd("--version").exit_code, 0);
  const auto none = nhmd("");
  EXPECT_EQ(none.exit_code, 3) << none.output;  // no command at all: CLI11's own message
}

TEST(UsageErrors, GenerateRefusesAShapeOptionItsKindDoesNotRead) {
  test::TempDir tmp;
  const std::string out = tmp / "box.vtk";
  auto r = nhmd(fmt::format("generate hex-box --radius 2 -o {}", out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("generate hex-box: --radius does not apply to this kind"));
  EXPECT_THAT(r.output, HasSubstr("--lo --hi --cells --jitter"));  // what it does read
  EXPECT_FALSE(fs::exists(out));
  r = nhmd(fmt::format("generate hex-box --cells 2 2 2 -o {}", out));
  EXPECT_EQ(r.exit_code, 0) << r.output;

  r = nhmd(fmt::format("generate tri-sphere --param cells=3,3,3 -o {}", tmp / "s.vtk"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--param does not apply"));
  r = nhmd(fmt::format("generate volume-case --cells 4 4 4 -o {} --tool-output {}", tmp / "t.vtk", tmp / "u.vtk"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--cells does not apply"));
  EXPECT_FALSE(fs::exists(tmp / "t.vtk"));

  r = nhmd(fmt::format("generate tri-sphere --fit {} -o {}", out, tmp / "s.vtk"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--fit does not apply"));
  r = nhmd(fmt::format("generate hex-box --margin 0.5 -o {}", tmp / "b2.vtk"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--margin applies only with --fit"));
  r = nhmd(fmt::format("generate hex-box --fit {} --margin 0.5 -o {}", out, tmp / "b2.vtk"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(UsageErrors, EveryOptionAKindListsIsAccepted) {
  // The other half of the rule: --list's options are taken as they are listed (the values are
  // each option's type; the lists themselves are proved in catalog_options_test.cpp).
  const gen::Kind* k = gen::find_kind("paper-fig8");
  ASSERT_NE(k, nullptr);
  test::TempDir tmp;
  const auto r = nhmd(fmt::format(
      "generate paper-fig8 --lo 0 0 0 --hi 1 1 1 --cells 6 6 6 --jitter 0.05 --radius 0.2 --length 0.5 --center 0.5 0.5 "
      "0.25 --axis 2 --block 2 --rings 2 --layers 3 -o {} --tool-output {}",
      tmp / "t.vtk", tmp / "u.vtk"));
  EXPECT_EQ(r.exit_code, 0) << r.output << "\nits options: " << k->options;
}

TEST(UsageErrors, BinaryAndMshVersionOnlyWhereTheFormatHasThem) {
  test::TempDir tmp;
  const std::string box = tmp / "box.vtk";
  ASSERT_EQ(nhmd(fmt::format("generate hex-box -o {}", box)).exit_code, 0);
  auto r = nhmd(fmt::format("convert {} {} --binary", box, tmp / "box.mesh"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--binary does not apply"));
  EXPECT_THAT(r.output, HasSubstr("the mesh format has no binary form"));
  EXPECT_FALSE(fs::exists(tmp / "box.mesh"));
  r = nhmd(fmt::format("convert {} {} --msh-version 2.2", box, tmp / "box.vtu"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--msh-version applies to MSH output only"));
  EXPECT_FALSE(fs::exists(tmp / "box.vtu"));
  EXPECT_EQ(nhmd(fmt::format("convert {} {} --binary --msh-version 2.2", box, tmp / "box.msh")).exit_code, 0);
  EXPECT_EQ(nhmd(fmt::format("convert {} {}", box, tmp / "box.mesh")).exit_code, 0);
  r = nhmd(fmt::format("generate hex-box --binary -o {}", tmp / "b.obj"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--binary does not apply"));
}

TEST(UsageErrors, InsertOptionsThatDoNothingForTheTarget) {
  test::TempDir tmp;
  const std::string plane = tmp / "plane.vtk", sphere = tmp / "sphere.vtk", lines = tmp / "lines.vtk";
  ASSERT_EQ(nhmd(fmt::format("generate quad-plane --lo 0 0 0 --hi 1 1 1 --cells 6 6 2 -o {}", plane)).exit_code, 0);
  ASSERT_EQ(nhmd(fmt::format("generate tri-sphere --subdivisions 1 -o {}", sphere)).exit_code, 0);
  ASSERT_EQ(nhmd(fmt::format("generate line-network --cells 6 6 6 -o {}", lines)).exit_code, 0);
  const std::string out = tmp / "out.vtu";
  for (const std::string opt : {"--violations v.vtu", "--no-extraction", "--no-merge-pockets", "--no-move-back",
                                "--offset-fraction 1"}) {
    const auto r = nhmd(fmt::format("insert {} {} -o {} {}", plane, sphere, out, opt));
    EXPECT_EQ(r.exit_code, 3) << opt << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("applies to volume targets only")) << opt;
    EXPECT_THAT(r.output, HasSubstr("is a surface target")) << opt;
    EXPECT_FALSE(fs::exists(out)) << opt;
  }
  auto r = nhmd(fmt::format("insert {} {} -o {} --room-rounds 3", lines, sphere, out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("is a line target"));
  r = nhmd(fmt::format("insert {} {} -o {} --paper-only --room-rounds 3", plane, sphere, out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--room-rounds has no effect with --paper-only"));
  EXPECT_FALSE(fs::exists(out));
  r = nhmd(fmt::format("insert {} {} -o {} --room-rounds 3", plane, sphere, out));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(UsageErrors, VolumeInsertOptionsThatCancel) {
  test::TempDir tmp;
  const std::string t = tmp / "t.vtk", s = tmp / "s.vtk", out = tmp / "out.vtu";
  ASSERT_EQ(nhmd(fmt::format("generate paper-fig11 -o {} --tool-output {}", t, s)).exit_code, 0);
  auto r = nhmd(fmt::format("insert {} {} -o {} --no-extraction --no-move-back", t, s, out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--no-move-back has no effect with --no-extraction"));
  r = nhmd(fmt::format("insert {} {} -o {} --paper-only --no-merge-pockets", t, s, out));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--no-merge-pockets has no effect with --paper-only"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(UsageErrors, ListSaysWhichCaseKindsInsertHandles) {
  const auto r = nhmd("generate --list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const gen::Kind& k : gen::all_kinds()) {
    const std::string key = std::string(k.name) + " ";  // a kind's entry starts its line
    const auto line = r.output.rfind(key, 0) == 0 ? std::string::npos : r.output.find("\n" + key);
    ASSERT_TRUE(r.output.rfind(key, 0) == 0 || line != std::string::npos) << k.name;
    const auto at = line == std::string::npos ? 0 : line + 1;
    const auto next = r.output.find('\n', r.output.find("options:", at));
    const std::string rest = r.output.substr(next + 1, r.output.find('\n', next + 1) - next - 1);
    if (k.role != gen::Role::insertion_case) {
      EXPECT_THAT(rest, Not(HasSubstr("nhmd insert:"))) << k.name;
      continue;
    }
    EXPECT_THAT(rest, HasSubstr(k.insert == gen::InsertSupport::yes ? "nhmd insert: yes" : "nhmd insert: part 3"))
        << k.name << ": " << rest;
  }
}

}  // namespace
}  // namespace nhmd
