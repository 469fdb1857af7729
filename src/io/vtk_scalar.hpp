// The scalar types of VTK data arrays (legacy names like "unsigned_char"/"vtktypeint64" and XML
// names like "UInt8"/"Int64"), their sizes, and decoding one value from bytes in either byte order.
#pragma once
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

namespace nhmd::io {

enum class VtkScalar : std::uint8_t { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

[[nodiscard]] int vtk_scalar_size(VtkScalar s);
[[nodiscard]] inline bool vtk_scalar_is_float(VtkScalar s) { return s == VtkScalar::f32 || s == VtkScalar::f64; }

/// Legacy .vtk type names (case-insensitive): bit is not supported; "long"/"vtkIdType" are 8 bytes.
[[nodiscard]] std::optional<VtkScalar> vtk_scalar_from_legacy(std::string_view name);
/// XML type names: Int8 .. UInt64, Float32, Float64 (case-sensitive, as VTK writes them).
[[nodiscard]] std::optional<VtkScalar> vtk_scalar_from_xml(std::string_view name);

/// One decoded value: integers exactly (u64 above INT64_MAX sets `overflow`), floats as double.
struct VtkValue {
  bool is_float = false;
  bool overflow = false;
  std::int64_t i = 0;
  double d = 0;
};

/// Decodes the value of type `s` stored at `p`; `swap` reverses its bytes first.
[[nodiscard]] VtkValue vtk_load(VtkScalar s, const char* p, bool swap);

}  // namespace nhmd::io
