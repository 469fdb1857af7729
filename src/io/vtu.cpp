// PLACEHOLDER: being written (owner: io helper). Replace this whole file.
#include <stdexcept>
#include "io/mesh_io.hpp"
namespace nhmd::io {
MeshArrays parse_vtu(std::string_view, const std::string& name) { throw std::logic_error(name + ": .vtu reader not yet written"); }
void format_vtu(std::ostream&, const MeshArrays&, bool) { throw std::logic_error("vtu writer not yet written"); }
}
