// PLACEHOLDER: being written (owner: io helper). Replace this whole file.
#include <stdexcept>
#include "io/mesh_io.hpp"
namespace nhmd::io {
MeshArrays read_surface(const std::string& path) { throw std::logic_error(path + ": surface reader not yet written"); }
void write_surface(const std::string& path, const MeshArrays&, bool) { throw std::logic_error(path + ": surface writer not yet written"); }
}
