// PLACEHOLDER: being written (owner: io helper). Replace this whole file.
#include <stdexcept>
#include "io/mesh_io.hpp"
namespace nhmd::io {
MeshArrays parse_medit(std::string_view, const std::string& name) { throw std::logic_error(name + ": .medit reader not yet written"); }
void format_medit(std::ostream&, const MeshArrays&) { throw std::logic_error("medit writer not yet written"); }
}
