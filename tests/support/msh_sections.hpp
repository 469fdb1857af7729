// A test's own reading of an ASCII MSH data section, independent of src/io: the values the
// reader under test must give, parsed by the format's words alone.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace nhmd::test {

/// tag -> values of the first `section` ("NodeData" or "ElementData") of an ASCII MSH file
/// (2.2 or 4.x: the same layout of string, real and integer tags, then one line per entity).
/// Empty if there is no such section.
[[nodiscard]] std::map<long, std::vector<double>> ascii_msh_data(const std::string& path, const std::string& section);

}  // namespace nhmd::test
