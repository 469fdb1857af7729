#include "io/zlib_util.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <limits>
#include <stdexcept>

#include "mesh/error.hpp"

namespace nhmd::io {

void zlib_inflate_exact(std::string_view in, std::size_t expected_size, std::string& out, const std::string& where) {
  if (expected_size > zlib_max_ratio * in.size() + 64)
    throw InputError(where + fmt::format("compressed block of {} bytes cannot inflate to the {} bytes its header states",
                                         in.size(), expected_size));
  if (in.size() > std::numeric_limits<uInt>::max() || expected_size > std::numeric_limits<uInt>::max())
    throw InputError(where + "compressed block too large");
  const std::size_t start = out.size();
  out.resize(start + expected_size);
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) throw InputError(where + "zlib initialisation failed");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  zs.avail_in = static_cast<uInt>(in.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data() + start);
  zs.avail_out = static_cast<uInt>(expected_size);
  int rc = inflate(&zs, Z_FINISH);
  const std::size_t produced = expected_size - zs.avail_out;
  // Output full but no stream end yet: one more byte of room tells a stream that holds more
  // than it should from one whose end marker had not been read yet.
  if (rc != Z_STREAM_END && zs.avail_out == 0) {
    unsigned char probe = 0;
    zs.next_out = &probe;
    zs.avail_out = 1;
    rc = inflate(&zs, Z_FINISH);
    if (zs.avail_out == 0) {
      inflateEnd(&zs);
      out.resize(start);
      throw InputError(where + fmt::format("compressed block inflates to more than the {} bytes its header states",
                                           expected_size));
    }
  }
  const char* msg = zs.msg;
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) {
    out.resize(start);
    if (rc == Z_BUF_ERROR || (rc == Z_OK && produced < expected_size))
      throw InputError(where + fmt::format("compressed block is truncated: inflated {} of {} bytes", produced, expected_size));
    throw InputError(where + fmt::format("corrupt zlib data ({})", msg != nullptr ? msg : zError(rc)));
  }
  if (produced != expected_size) {
    out.resize(start);
    throw InputError(where + fmt::format("compressed block inflates to {} bytes, its header states {}", produced,
                                         expected_size));
  }
}

std::string zlib_deflate(std::string_view in) {
  uLongf n = compressBound(static_cast<uLong>(in.size()));
  std::string out(n, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(in.data()),
                static_cast<uLong>(in.size()), Z_DEFAULT_COMPRESSION) != Z_OK)
    throw std::runtime_error("zlib compress2 failed");
  out.resize(n);
  return out;
}

}  // namespace nhmd::io
