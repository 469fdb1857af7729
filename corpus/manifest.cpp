#include "manifest.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>

#include "io/file_util.hpp"
#include "mesh/error.hpp"

namespace nhmd::corpus {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::optional<CaseRow> find_row_in(const std::string& manifest, const std::string& id) {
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
    if (f[0] == id) return CaseRow{f[0], f[1], f[2], f[3], f[4], f[5], f[6]};
  }
  return std::nullopt;
}

}  // namespace

bool CaseRow::expects_error() const { return expect.rfind("error", 0) == 0; }

bool CaseRow::has_label(const std::string& l) const {
  std::istringstream s(labels);
  for (std::string w; std::getline(s, w, ',');)
    if (trim(w) == l) return true;
  return false;
}

bool CaseRow::expects(const std::string& word) const {
  std::istringstream s(expect);
  for (std::string w; s >> w;)
    if (w == word) return true;
  return false;
}

std::vector<std::string> CaseRow::properties() const {
  std::vector<std::string> props;
  std::istringstream s(expect);
  std::string w;
  s >> w;
  for (; s >> w;) props.push_back(w);
  return props;
}

const std::vector<std::string>& known_properties() {
  static const std::vector<std::string> p = {"tool-kept",     "outside",
                                             "conforming",    "valid",
                                             "volume=target", "volume=target-enclosed",
                                             "volume=union",  "deterministic",
                                             "boundary-cells"};
  return p;
}

CaseRow find_row(const std::string& corpus, const std::string& id) {
  for (const std::string& m : {corpus + "/manifest", corpus + "/regressions/manifest"})
    if (auto row = find_row_in(m, id)) return *row;
  throw InputError(fmt::format("{}/manifest, {}/regressions/manifest: no case '{}'", corpus, corpus, id));
}

}  // namespace nhmd::corpus
