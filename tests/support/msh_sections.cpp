#include "support/msh_sections.hpp"

#include <fstream>

namespace nhmd::test {

std::map<long, std::vector<double>> ascii_msh_data(const std::string& path, const std::string& section) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line != "$" + section) {}
  std::map<long, std::vector<double>> out;
  if (!in) return out;
  int ns = 0, nr = 0, ni = 0;
  in >> ns;
  std::getline(in, line);
  for (int k = 0; k < ns; ++k) std::getline(in, line);
  in >> nr;
  for (int k = 0; k < nr; ++k) in >> line;
  in >> ni;
  std::vector<long> ints(ni);
  for (auto& v : ints) in >> v;
  for (long e = 0; ni >= 3 && e < ints[2]; ++e) {
    long tag = 0;
    in >> tag;
    std::vector<double> v(ints[1]);
    for (auto& x : v) in >> x;
    out[tag] = v;
  }
  return out;
}

}  // namespace nhmd::test
