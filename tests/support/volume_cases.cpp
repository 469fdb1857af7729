#include "support/volume_cases.hpp"

#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "support/insert_cases.hpp"

namespace nhmd::test {

gen::VolumeCaseSpec volume_case_spec(std::uint64_t seed, std::string_view params) {
  std::map<std::string, std::string> words;
  std::istringstream in{std::string(params)};
  for (std::string w; in >> w;) {
    const auto eq = w.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("volume case word without '=': " + w);
    words[w.substr(0, eq)] = w.substr(eq + 1);
  }
  const gen::VolumeCaseConstraints fixed = gen::volume_constraints_from_params(words);
  const gen::VolumeCaseSpec spec = gen::draw_volume_case(seed, fixed);
  // Every field given: the draw keeps them all, so the spec is exactly the words.
  for (const auto& [key, value] : words)
    if (spec.params().at(key) != value)
      throw std::invalid_argument("volume case field " + key + "=" + value + " was redrawn: give every field");
  if (spec.params().size() != words.size()) throw std::invalid_argument("volume case: give every field");
  return spec;
}

::testing::AssertionResult inserted_and_valid(const gen::VolumeCaseSpec& spec, const gen::VolumeCase& c,
                                              const insert::InsertResult& r) {
  if (!r.report.ok())
    return ::testing::AssertionFailure() << spec.command() << "\nnot inserted:\n" << joined(r.report.failures, 5);
  const auto own = check_insertion(c.target, c.tool, r.mesh);
  if (!own.empty()) return ::testing::AssertionFailure() << spec.command() << "\nour own checks:\n" << joined(own);
  const auto oracles = reference_check(c.target, c.tool, r.mesh);
  if (!oracles.empty())
    return ::testing::AssertionFailure() << spec.command() << "\nthe reference oracles:\n" << joined(oracles);
  return ::testing::AssertionSuccess();
}

}  // namespace nhmd::test
