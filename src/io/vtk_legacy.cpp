// PLACEHOLDER: being written (owner: io helper). Replace this whole file.
#include <stdexcept>
#include "io/mesh_io.hpp"
namespace nhmd::io {
MeshArrays parse_vtk(std::string_view, const std::string& name) { throw std::logic_error(name + ": .vtk reader not yet written"); }
void format_vtk(std::ostream&, const MeshArrays&, bool) { throw std::logic_error("vtk writer not yet written"); }
}
