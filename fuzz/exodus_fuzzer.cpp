// libFuzzer target: the Exodus II reader (netCDF classic or netCDF-4 bytes through libexodusii),
// written back to Exodus and read again (file_roundtrip.hpp).
#include "file_roundtrip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > nhmd::fuzz::max_input_size) return 0;
  nhmd::fuzz::file_read_write_read(data, size, "exo", false);
  return 0;
}
