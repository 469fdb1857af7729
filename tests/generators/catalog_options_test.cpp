// The option lists of the generator catalogue are exact (generators/catalog.hpp, Kind::options):
// `nhmd generate` refuses an option a kind does not list, so a list that forgot an option
// would refuse a working command, and one that names an unused option would let it pass in
// silence. For every kind and every shape option: the kind lists the option exactly when
// setting it (to a value no kind has as its default) changes what the kind makes.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "generators/catalog.hpp"
#include "support/mesh_checks.hpp"

namespace nhmd::gen {
namespace {

bool same(const Generated& a, const Generated& b) {
  using gen_test::same_arrays;
  return same_arrays(a.mesh, b.mesh) && a.tool.has_value() == b.tool.has_value() &&
         (!a.tool || same_arrays(*a.tool, *b.tool));
}

// One setting per shape option, each a value that is no kind's default (the defaults are in
// generators/catalog.cpp) and valid for every kind that reads it.
const std::vector<std::pair<std::string_view, std::function<void(Params&)>>>& settings() {
  static const std::vector<std::pair<std::string_view, std::function<void(Params&)>>> s = {
      {"--lo", [](Params& p) { p.lo = std::array<double, 3>{-0.05, -0.07, -0.03}; }},
      {"--hi", [](Params& p) { p.hi = std::array<double, 3>{1.05, 1.07, 1.03}; }},
      {"--cells", [](Params& p) { p.cells = std::array<int, 3>{5, 7, 6}; }},
      {"--jitter", [](Params& p) { p.jitter = 0.05; }},
      {"--split", [](Params& p) { p.split = 5; }},
      {"--radius", [](Params& p) { p.radius = 0.21; }},
      {"--inner-radius", [](Params& p) { p.inner_radius = 0.07; }},
      {"--length", [](Params& p) { p.length = 0.47; }},
      {"--center", [](Params& p) { p.center = std::array<double, 3>{0.51, 0.49, 0.52}; }},
      {"--axis", [](Params& p) { p.axis = 1; }},
      {"--subdivisions", [](Params& p) { p.subdivisions = 3; }},
      {"--block", [](Params& p) { p.block = 3; }},
      {"--rings", [](Params& p) { p.rings = 3; }},
      {"--layers", [](Params& p) { p.layers = 5; }},
      {"--around", [](Params& p) { p.around = 12; }},
      {"--spacing", [](Params& p) { p.spacing = 3; }},
      {"--param", [](Params& p) { p.case_params["cells"] = "3,4,5"; }},
  };
  return s;
}

TEST(CatalogOptions, EverySettingIsAShapeOption) {
  const auto all = shape_options();
  ASSERT_EQ(settings().size(), all.size());
  for (const auto& [name, set] : settings())
    EXPECT_NE(std::find(all.begin(), all.end(), name), all.end()) << name;
}

TEST(CatalogOptions, ListedExactlyWhenTheOptionChangesTheOutput) {
  for (const Kind& kind : all_kinds()) {
    const std::vector<std::string_view> listed = option_names(kind);
    for (std::string_view name : listed) {
      const auto all = shape_options();
      EXPECT_NE(std::find(all.begin(), all.end(), name), all.end())
          << kind.name << " lists " << name << ", which is no shape option";
    }
    Params base;
    base.seed = 3;
    const Generated plain = generate(kind, base);
    for (const auto& [name, set] : settings()) {
      Params p = base;
      set(p);
      bool changed = false;
      std::string why;
      try {
        changed = !same(plain, generate(kind, p));
      } catch (const std::exception& e) {
        changed = true;  // the kind reads the option (and refuses this value of it)
        why = std::string(" (it throws: ") + e.what() + ")";
      }
      const bool lists = std::find(listed.begin(), listed.end(), name) != listed.end();
      EXPECT_EQ(lists, changed) << kind.name << ": " << name << (changed ? " changes" : " does not change")
                                << " the output" << why << ", but the kind "
                                << (lists ? "lists" : "does not list") << " it (options: \"" << kind.options
                                << "\")";
    }
  }
}

TEST(CatalogOptions, OptionNamesAreTheDashedWords) {
  const Kind* hull = find_kind("quad-hull");
  ASSERT_NE(hull, nullptr);
  std::vector<std::string_view> names = option_names(*hull);
  for (std::string_view n : names) EXPECT_TRUE(n.starts_with("--")) << n;
  EXPECT_NE(std::find(names.begin(), names.end(), "--cells"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "(along,"), names.end());
}

}  // namespace
}  // namespace nhmd::gen
