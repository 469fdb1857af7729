// libFuzzer target: the CGNS reader (HDF5 or ADF bytes through libcgns), written back to CGNS and
// read again (file_roundtrip.hpp).
#include "file_roundtrip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > nhmd::fuzz::max_input_size) return 0;
  nhmd::fuzz::file_read_write_read(data, size, "cgns", true);
  return 0;
}
