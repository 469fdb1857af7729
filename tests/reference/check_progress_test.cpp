// `nhmd check`'s progress (issue 17): each oracle reports its stage and how far it is
// (reference/heartbeat.hpp) while it runs; the CLI prints at most one such line a second once
// the run has passed 1 s, nothing under --quiet, and the JSON is the same bytes either way.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "generators/box.hpp"
#include "io/mesh_io.hpp"
#include "reference/check.hpp"
#include "support/files.hpp"

namespace nhmd::test {
namespace {

struct Beat {
  std::string oracle, stage;
  std::size_t done, total;
};

TEST(CheckProgress, EveryOracleBeatsAndTheReportDoesNotChange) {
  const MeshArrays m = gen::hex_box({{0, 0, 0}, {1, 1, 1}, {20, 20, 20}});
  std::vector<Beat> beats;
  ref::CheckOptions with;
  with.heartbeat = [&](std::string_view oracle, std::string_view stage, std::size_t done, std::size_t total) {
    beats.push_back({std::string(oracle), std::string(stage), done, total});
  };
  const ref::CheckReport a = ref::check_mesh(m, with);
  const ref::CheckReport b = ref::check_mesh(m, ref::CheckOptions{});
  EXPECT_EQ(ref::to_json(a).dump(), ref::to_json(b).dump());
  std::map<std::string, std::size_t> per_oracle;
  std::map<std::pair<std::string, std::string>, std::size_t> last;
  std::vector<std::string> order;
  for (const Beat& x : beats) {
    ++per_oracle[x.oracle];
    if (order.empty() || order.back() != x.oracle) order.push_back(x.oracle);
    if (x.total > 0) EXPECT_LT(x.done, x.total) << x.oracle << " " << x.stage;
    EXPECT_EQ(x.done % 4096, 0u) << x.oracle << " " << x.stage;  // only every 4096th item reaches the sink
    auto [it, fresh] = last.try_emplace({x.oracle, x.stage}, x.done);
    if (!fresh) EXPECT_GE(x.done, it->second) << x.oracle << " " << x.stage;
    it->second = x.done;
  }
  // Each oracle beats while it runs, in the order they run, and more than once where it is long.
  EXPECT_EQ(order, (std::vector<std::string>{"validity", "conformity", "overlap"}));
  EXPECT_GE(per_oracle["validity"], 2u);  // 8000 cells: at 0 and 4096
  EXPECT_GE(per_oracle["conformity"], 3u);
  EXPECT_GE(per_oracle["overlap"], 1u);
  // No sink installed outside a check: a stray heartbeat goes nowhere.
  ref::heartbeat("outside", 0, 0);
  EXPECT_EQ(beats.size(), static_cast<std::size_t>(per_oracle["validity"] + per_oracle["conformity"] + per_oracle["overlap"]));
}

TEST(CheckProgress, CliQuietAndJsonUnchanged) {
  TempDir d;
  io::write_mesh(d / "m.vtk", gen::tet_box({{0, 0, 0}, {1, 1, 1}, {26, 26, 26}, 0.1, 7}, 6));
  auto run = [&](const std::string& opt, std::string& err) {
    const std::string e = d / "err.txt";
    const auto t0 = std::chrono::steady_clock::now();
    const CommandResult r = run_command(std::string(NHMD_CLI) + " check " + shell_quote(d / "m.vtk") + " --json - " + opt +
                                        " 2> " + shell_quote(e));
    EXPECT_EQ(r.exit_code, 0) << read_text_file(e);
    err = read_text_file(e);
    return std::make_pair(r.output, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  std::string quiet_err, loud_err;
  const auto [quiet_json, quiet_s] = run("--quiet", quiet_err);
  const auto [loud_json, loud_s] = run("", loud_err);
  EXPECT_EQ(quiet_json, loud_json);  // the JSON does not see the progress
  EXPECT_EQ(quiet_err.find("nhmd check:"), std::string::npos) << quiet_err;
  const std::regex beat(R"(nhmd check: [0-9.]+ s: (validity|conformity|overlap): [a-z ]+( [0-9]+%?)?\n)");
  if (loud_s < 2.5)
    GTEST_SKIP() << "the check took " << loud_s << " s (under 2.5 s): too fast to be sure a heartbeat falls due";
  EXPECT_TRUE(std::regex_search(loud_err, beat)) << "no heartbeat in a " << loud_s << " s check:\n" << loud_err;
  (void)quiet_s;
}

}  // namespace
}  // namespace nhmd::test
