// PLACEHOLDER: being written (owner: io helper). Replace this whole file.
#include <stdexcept>
#include "io/mesh_io.hpp"
namespace nhmd::io {
MeshArrays parse_msh(std::string_view, const std::string& name) { throw std::logic_error(name + ": .msh reader not yet written"); }
void format_msh(std::ostream&, const MeshArrays&, const std::string&, bool) { throw std::logic_error("msh writer not yet written"); }
}
