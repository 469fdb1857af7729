// nhmd_volume_campaign: the figures of issue 13 ("success over >= 1000 random volume cases per
// target type"). Runs N random volume cases per target type (generators/volume_case.hpp: the
// target type fixed, everything else drawn from seed S+i), inserts each with insert_mesh (the
// pipeline under test; inputs trusted: the generator's tests show they pass the input check)
// and judges every output with the reference oracles (ref::check_insertion_output: the
// oracles share no code with src/insert). Each case ends as
//   passed     inserted, the output passes every oracle (remedied: the report counts a room
//              round or a remedy: room_rounds, remedy_point/split/side/move_less/offset);
//   failed     insert_mesh reported failures (nothing would be written);
//   oracle     inserted, but the output fails an oracle: a bug (exit 1);
//   error      an exception: from the pipeline or an oracle (exit 1).
// Prints one table (per target type, then per tool type), writes DIR/summary.json,
// DIR/cases.jsonl (one line per case) and DIR/manifest: a corpus/regressions row for every
// failed, oracle or error case (files DIR/regressions/NAME.{target,tool}.vtk, made by the row's
// command; `unfilled` on rows that are reported failures: the corpus gate says where the tool is
// not clear of the boundary cells, and such a row takes `pending` instead), ready to copy into
// corpus/regressions/.
//
// usage: nhmd_volume_campaign [--per-type N] [--seed S] [--out DIR] [--shard K/M] [--targets hex,tet,...]
//        [--note TEXT]   (TEXT goes into each row's comment: the commit that was run, say)
//        [--seed-list FILE] (the seeds in FILE, one per line, instead of S..S+N-1: re-running the
//                         cases a change touched, or the failures of an earlier campaign)
//        [--draw-only]   (draw and build the cases, no insertion: cases.jsonl has each spec, for the
//                         distribution of what is drawn)
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "generators/volume_case.hpp"
#include "insert/insert.hpp"
#include "io/mesh_io.hpp"
#include "reference/check.hpp"

namespace {

using namespace nhmd;
namespace fs = std::filesystem;

// Remedies the report counts: room rounds always; the front's remedies where the report has
// them (the fields come with the volume pipeline, insert.hpp).
template <typename Report>
std::size_t remedies(const Report& r) {
  std::size_t n = r.room_rounds;
  if constexpr (requires { r.remedy_point; }) n += r.remedy_point + r.remedy_split + r.remedy_side;
  if constexpr (requires { r.remedy_merge; }) n += r.remedy_merge + r.remedy_move_back;
  if constexpr (requires { r.remedy_move_less; }) n += r.remedy_move_less;
  if constexpr (requires { r.remedy_offset; }) n += r.remedy_offset;
  return n;
}

struct Tally {
  std::size_t cases = 0, passed = 0, remedied = 0, failed = 0, oracle = 0, error = 0;
  double insert_s = 0, check_s = 0;
  void add(const Tally& o) {
    cases += o.cases, passed += o.passed, remedied += o.remedied, failed += o.failed, oracle += o.oracle,
        error += o.error, insert_s += o.insert_s, check_s += o.check_s;
  }
};

nlohmann::json to_json(const Tally& t) {
  return {{"cases", t.cases},   {"passed", t.passed}, {"remedied", t.remedied}, {"failed", t.failed},
          {"oracle", t.oracle}, {"error", t.error},   {"insert_seconds", t.insert_s}, {"check_seconds", t.check_s}};
}

std::string row(const std::string& label, const Tally& t) {
  const double pct = t.cases ? 100.0 * t.passed / t.cases : 0;
  return fmt::format("{:<27} {:>6} {:>7} {:>6.2f}% {:>8} {:>6} {:>6} {:>6} {:>9.1f} {:>9.1f}", label, t.cases, t.passed,
                     pct, t.remedied, t.failed, t.oracle, t.error, t.insert_s, t.check_s);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// The kind of a failure line, for the tally of reasons: its text before the first
// parenthesis, each run of digits written N ("after 3 room rounds the removal reaches the
// target's boundary (12 faces ..." -> "after N room rounds the removal reaches the target's
// boundary"), at most 100 characters.
std::string reason(const std::string& line) {
  std::string r;
  for (std::size_t i = 0; i < line.size() && line[i] != '(' && r.size() < 100; ++i) {
    if (std::isdigit(static_cast<unsigned char>(line[i]))) {
      while (i + 1 < line.size() && std::isdigit(static_cast<unsigned char>(line[i + 1]))) ++i;
      r += 'N';
    } else {
      r += line[i];
    }
  }
  while (!r.empty() && (r.back() == ' ' || r.back() == ':')) r.pop_back();
  return r;
}

int usage(const std::string& why) {
  std::cerr << "nhmd_volume_campaign: " << why
            << "\nusage: nhmd_volume_campaign [--per-type N] [--seed S] [--seed-list FILE] [--out DIR] [--shard K/M]"
               " [--targets hex,tet,prism,hybrid] [--note TEXT] [--draw-only]\n";
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t per_type = 10;
  std::uint64_t seed = 1;
  std::string out = "volume-campaign", note;
  std::size_t shard = 0, shards = 1;
  bool draw_only = false;
  std::vector<std::uint64_t> seed_list;
  std::vector<gen::TargetType> targets(gen::all_target_types.begin(), gen::all_target_types.end());
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--per-type") per_type = std::stoul(value());
      else if (a == "--seed") seed = std::stoull(value());
      else if (a == "--out") out = value();
      else if (a == "--note") note = value();
      else if (a == "--draw-only") draw_only = true;
      else if (a == "--seed-list") {
        const std::string file = value();
        std::ifstream in(file);
        if (!in) throw std::invalid_argument("--seed-list: cannot read " + file);
        std::uint64_t v = 0;
        while (in >> v) seed_list.push_back(v);
        if (!in.eof()) throw std::invalid_argument("--seed-list: " + file + " holds something that is not a seed");
        if (seed_list.empty()) throw std::invalid_argument("--seed-list: " + file + " holds no seed");
      }
      else if (a == "--shard") {
        const std::string v = value();
        const auto slash = v.find('/');
        if (slash == std::string::npos) throw std::invalid_argument("--shard K/M");
        shard = std::stoul(v.substr(0, slash));
        shards = std::stoul(v.substr(slash + 1));
        if (shards == 0 || shard >= shards) throw std::invalid_argument("--shard K/M needs 0 <= K < M");
      } else if (a == "--targets") {
        targets.clear();
        std::string v = value();
        for (std::size_t p = 0; p <= v.size();) {
          const std::size_t q = std::min(v.find(',', p), v.size());
          targets.push_back(gen::target_type_from_name(v.substr(p, q - p)));
          p = q + 1;
        }
      } else {
        return usage("unknown argument " + a);
      }
    }
  } catch (const std::exception& e) {
    return usage(e.what());
  }

  fs::create_directories(fs::path(out) / "regressions");
  std::ofstream cases_file(fs::path(out) / "cases.jsonl");
  std::ofstream manifest(fs::path(out) / "manifest");
  manifest << "# volume campaign rows (corpus/regressions/manifest's format): copy the rows and their files into\n"
              "# corpus/regressions/ (see its README); 'unfilled' rows are reported failures, the others outputs that\n"
              "# failed an oracle or that an oracle could not judge (error).\n";
  std::map<std::string, Tally> by_target, by_tool;
  std::map<std::string, std::size_t> reasons;  // failure kind -> cases that report it
  Tally all;
  const auto start = std::chrono::steady_clock::now();
  std::size_t index = 0;
  if (!seed_list.empty()) per_type = seed_list.size();
  for (gen::TargetType target : targets)
    for (std::size_t i = 0; i < per_type; ++i, ++index) {
      if (index % shards != shard) continue;
      const std::uint64_t case_seed = seed_list.empty() ? seed + i : seed_list[i];
      gen::VolumeCaseConstraints fixed;
      fixed.target = target;
      Tally t;
      t.cases = 1;
      nlohmann::json line;
      std::string outcome, why;
      gen::VolumeCaseSpec spec;
      bool drawn = false;
      try {
        spec = gen::draw_volume_case(case_seed, fixed);
        drawn = true;
        const gen::VolumeCase c = gen::build_volume_case(spec);
        line["command"] = spec.command();
        line["spec"] = spec.params();
        line["target_cells"] = c.target.num_cells();
        line["tool_cells"] = c.tool.num_cells();
        if (draw_only) {
          cases_file << line.dump() << "\n";
          continue;
        }
        insert::InsertOptions o;
        o.trust_inputs = true;
        auto t0 = std::chrono::steady_clock::now();
        const insert::InsertResult r = insert::insert_mesh(c.target, c.tool, o);
        t.insert_s = seconds_since(t0);
        line["remedies"] = remedies(r.report);
        line["room_rounds"] = r.report.room_rounds;
        // Per remedy, for the figures of how many cases needed which.
        line["remedy"] = {{"point", r.report.remedy_point},         {"split", r.report.remedy_split},
                          {"side", r.report.remedy_side},           {"merge", r.report.remedy_merge},
                          {"move_less", r.report.remedy_move_less}, {"move_back", r.report.remedy_move_back},
                          {"offset_runs", r.report.remedy_offset}};
        line["removed_room"] = r.report.removed_room;
        if (!r.report.ok()) {
          outcome = "failed";
          why = first_line(r.report.failures.front());
          t.failed = 1;
          std::set<std::string> kinds;
          for (const std::string& f : r.report.failures) kinds.insert(reason(first_line(f)));
          for (const std::string& k : kinds) ++reasons[k];
          line["failures"] = r.report.failures.size();
          line["failure_kinds"] = kinds;
        } else {
          t0 = std::chrono::steady_clock::now();
          const ref::CheckReport rep = ref::check_insertion_output(r.mesh, c.target, c.tool);
          t.check_s = seconds_since(t0);
          if (rep.passed()) {
            outcome = "passed";
            t.passed = 1;
            t.remedied = remedies(r.report) > 0;
          } else {
            outcome = "oracle";
            why = ref::summary_text(rep);
            t.oracle = 1;
          }
        }
      } catch (const std::exception& e) {
        outcome = "error";
        why = e.what();
        t.error = 1;
      }
      line["seed"] = case_seed;
      line["target"] = gen::name(spec.target);
      line["tool"] = gen::name(spec.tool);
      line["outcome"] = outcome;
      line["insert_seconds"] = t.insert_s;
      line["check_seconds"] = t.check_s;
      if (!why.empty()) line["why"] = why;
      cases_file << line.dump() << "\n" << std::flush;
      by_target[std::string(gen::name(target))].add(t);
      by_tool[std::string(gen::name(spec.tool))].add(t);
      all.add(t);
      if (outcome == "failed" || outcome == "oracle" || (outcome == "error" && drawn)) {
        const std::string id = fmt::format("prop-volume-{}-{}-seed{}", gen::name(spec.target), gen::name(spec.tool), case_seed);
        const std::string target_file = id + ".target.vtk", tool_file = id + ".tool.vtk";
        try {
          const gen::VolumeCase c = gen::build_volume_case(spec);
          io::write_mesh((fs::path(out) / "regressions" / target_file).string(), c.target);
          io::write_mesh((fs::path(out) / "regressions" / tool_file).string(), c.tool);
        } catch (const std::exception& e) {
          std::cerr << id << ": could not write its files: " << e.what() << "\n";
        }
        const char* volume = gen::is_shell(spec.tool) ? "volume=target-enclosed" : "volume=target";
        manifest << fmt::format("# {} (nhmd_volume_campaign, case seed {}{}{}): {}\n", outcome, case_seed, note.empty() ? "" : ", ",
                                note, first_line(why));
        manifest << fmt::format("regression-{} | regression | regressions/{} | regressions/{} | ok tool-kept outside "
                                "conforming valid {} deterministic | regression,smoke,volume{} | {}\n",
                                id, target_file, tool_file, volume, outcome == "failed" ? ",unfilled" : "",
                                spec.command(target_file, tool_file))
                 << std::flush;
      }
      if (outcome != "passed") std::cerr << fmt::format("{} seed {}: {}: {}\n", gen::name(target), case_seed, outcome, first_line(why));
    }

  const std::string head = fmt::format("{:<27} {:>6} {:>7} {:>7} {:>8} {:>6} {:>6} {:>6} {:>9} {:>9}", "kind", "cases",
                                       "passed", "", "remedied", "failed", "oracle", "error", "insert_s", "check_s");
  std::cout << fmt::format("volume campaign: {} cases per target type, seeds {}, shard {}/{}, {:.1f} s\n", per_type,
                           seed_list.empty() ? fmt::format("{}..{}", seed, seed + per_type - 1) : "from --seed-list",
                           shard, shards, seconds_since(start));
  std::cout << head << "\n";
  for (const auto& [k, t] : by_target) std::cout << row("target " + k, t) << "\n";
  for (const auto& [k, t] : by_tool) std::cout << row("tool " + k, t) << "\n";
  std::cout << row("all", all) << "\n";
  if (!reasons.empty()) std::cout << "reported failures by kind (cases that report it):\n";
  for (const auto& [k, n] : reasons) std::cout << fmt::format("  {:>6}  {}\n", n, k);
  nlohmann::json summary = to_json(all);
  summary["per_type"] = per_type;
  summary["seed"] = seed;
  if (!seed_list.empty()) summary["seed_list"] = seed_list;
  summary["shard"] = fmt::format("{}/{}", shard, shards);
  for (const auto& [k, t] : by_target) summary["targets"][k] = to_json(t);
  for (const auto& [k, t] : by_tool) summary["tools"][k] = to_json(t);
  for (const auto& [k, n] : reasons) summary["failure_kinds"][k] = n;
  std::ofstream(fs::path(out) / "summary.json") << summary.dump(2) << "\n";
  return all.oracle || all.error ? 1 : 0;
}
