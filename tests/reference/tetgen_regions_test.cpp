// The TetGen wrapper's region volume (reference/tetgen_wrap.hpp) on a PLC where TetGen 1.5.0
// itself leaves tets of a seeded region with attribute 0 (data/tetgen/README.md): the volume
// of the region must still be the volume the PLC encloses (its triangles are oriented out of
// the region, and the region is all of its inside but for the unseeded cavity it surrounds).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "reference/tetgen_wrap.hpp"

namespace nhmd {
namespace {

struct SmeshWithSeeds {
  ref::tetgen::Plc plc;
  std::vector<std::array<double, 4>> seeds;
};

/// Reads the .smesh subset of the fixture: 0-based points, triangles, no holes, region seeds
/// (x y z attribute volume-constraint).
SmeshWithSeeds read_fixture(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  SmeshWithSeeds s;
  std::size_t n = 0, dim = 0, a = 0, b = 0;
  in >> n >> dim >> a >> b;
  s.plc.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t id = 0;
    in >> id >> s.plc.points[i][0] >> s.plc.points[i][1] >> s.plc.points[i][2];
  }
  std::size_t m = 0, markers = 0;
  in >> m >> markers;
  s.plc.triangles.resize(m);
  for (auto& t : s.plc.triangles) {
    int k = 0;
    in >> k >> t[0] >> t[1] >> t[2];
  }
  std::size_t holes = 0, regions = 0;
  in >> holes >> regions;
  s.seeds.resize(regions);
  for (auto& r : s.seeds) {
    std::size_t id = 0;
    double constraint = 0;
    in >> id >> r[0] >> r[1] >> r[2] >> r[3] >> constraint;
  }
  EXPECT_TRUE(in) << path << ": truncated";
  return s;
}

/// The signed volume the oriented triangles enclose (divergence theorem, about the origin).
double enclosed(const ref::tetgen::Plc& plc) {
  double v = 0;
  for (const auto& t : plc.triangles) {
    const auto &p = plc.points[t[0]], &q = plc.points[t[1]], &r = plc.points[t[2]];
    v += p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0]);
  }
  return v / 6;
}

TEST(TetgenRegions, AttributesTetgenDropsAreTakenFromTheirComponent) {
  const auto s = read_fixture(std::string(NHMD_SOURCE_DIR) + "/data/tetgen/attribute-loss.smesh");
  ASSERT_EQ(s.plc.points.size(), 75u);
  ASSERT_EQ(s.plc.triangles.size(), 142u);
  ASSERT_EQ(s.seeds.size(), 437u);
  const double expected = enclosed(s.plc);
  ASSERT_GT(expected, 0);
  // The switches of the insertion oracle's gap check: -Y makes TetGen add its Steiner points
  // inside, where the attributes are lost.
  const double v = ref::tetgen::region_volume(s.plc, "pQAYM", s.seeds, 1);
  EXPECT_NEAR(v, expected, 1e-9 * expected);
  // And what TetGen itself reports: some of its tets do carry attribute 0 in the region, so
  // that this fixture still shows the loss the wrapper repairs.
  const auto tm = ref::tetgen::tetrahedralize(s.plc, "pQAYM", s.seeds);
  double raw = 0;
  for (std::size_t t = 0; t < tm.tets.size(); ++t) {
    if (tm.attributes[t] != 1) continue;
    const auto &a = tm.points[tm.tets[t][0]], &b = tm.points[tm.tets[t][1]], &c = tm.points[tm.tets[t][2]],
               &d = tm.points[tm.tets[t][3]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                 z[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    raw += std::abs(u[0] * (w[1] * z[2] - w[2] * z[1]) - u[1] * (w[0] * z[2] - w[2] * z[0]) +
                    u[2] * (w[0] * z[1] - w[1] * z[0])) / 6;
  }
  EXPECT_LT(raw, expected * (1 - 1e-6)) << "TetGen no longer drops attributes here: the fixture tests nothing";
}

}  // namespace
}  // namespace nhmd
