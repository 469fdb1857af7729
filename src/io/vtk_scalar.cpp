#include "io/vtk_scalar.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <string>

namespace nhmd::io {
namespace {

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

template <class T>
T load(const char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

}  // namespace

int vtk_scalar_size(VtkScalar s) {
  switch (s) {
    case VtkScalar::i8: case VtkScalar::u8: return 1;
    case VtkScalar::i16: case VtkScalar::u16: return 2;
    case VtkScalar::i32: case VtkScalar::u32: case VtkScalar::f32: return 4;
    case VtkScalar::i64: case VtkScalar::u64: case VtkScalar::f64: return 8;
  }
  return 8;
}

std::optional<VtkScalar> vtk_scalar_from_legacy(std::string_view n) {
  static constexpr std::pair<std::string_view, VtkScalar> names[] = {
      {"char", VtkScalar::i8},           {"unsigned_char", VtkScalar::u8},   {"short", VtkScalar::i16},
      {"unsigned_short", VtkScalar::u16}, {"int", VtkScalar::i32},           {"unsigned_int", VtkScalar::u32},
      {"long", VtkScalar::i64},          {"unsigned_long", VtkScalar::u64},  {"vtkidtype", VtkScalar::i64},
      {"float", VtkScalar::f32},         {"double", VtkScalar::f64},         {"vtktypeint8", VtkScalar::i8},
      {"vtktypeuint8", VtkScalar::u8},   {"vtktypeint16", VtkScalar::i16},   {"vtktypeuint16", VtkScalar::u16},
      {"vtktypeint32", VtkScalar::i32},  {"vtktypeuint32", VtkScalar::u32},  {"vtktypeint64", VtkScalar::i64},
      {"vtktypeuint64", VtkScalar::u64}, {"vtktypefloat32", VtkScalar::f32}, {"vtktypefloat64", VtkScalar::f64},
      {"signed_char", VtkScalar::i8}};
  for (const auto& [k, v] : names)
    if (iequals(n, k)) return v;
  return std::nullopt;
}

std::optional<VtkScalar> vtk_scalar_from_xml(std::string_view n) {
  static constexpr std::pair<std::string_view, VtkScalar> names[] = {
      {"Int8", VtkScalar::i8},   {"UInt8", VtkScalar::u8},   {"Int16", VtkScalar::i16}, {"UInt16", VtkScalar::u16},
      {"Int32", VtkScalar::i32}, {"UInt32", VtkScalar::u32}, {"Int64", VtkScalar::i64}, {"UInt64", VtkScalar::u64},
      {"Float32", VtkScalar::f32}, {"Float64", VtkScalar::f64}};
  for (const auto& [k, v] : names)
    if (n == k) return v;
  return std::nullopt;
}

VtkValue vtk_load(VtkScalar s, const char* p, bool swap) {
  VtkValue v;
  switch (s) {
    case VtkScalar::i8: v.i = load<std::int8_t>(p, swap); break;
    case VtkScalar::u8: v.i = load<std::uint8_t>(p, swap); break;
    case VtkScalar::i16: v.i = load<std::int16_t>(p, swap); break;
    case VtkScalar::u16: v.i = load<std::uint16_t>(p, swap); break;
    case VtkScalar::i32: v.i = load<std::int32_t>(p, swap); break;
    case VtkScalar::u32: v.i = load<std::uint32_t>(p, swap); break;
    case VtkScalar::i64: v.i = load<std::int64_t>(p, swap); break;
    case VtkScalar::u64: {
      const auto u = load<std::uint64_t>(p, swap);
      v.overflow = u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
      v.i = v.overflow ? 0 : static_cast<std::int64_t>(u);
      break;
    }
    case VtkScalar::f32: v.is_float = true; v.d = load<float>(p, swap); break;
    case VtkScalar::f64: v.is_float = true; v.d = load<double>(p, swap); break;
  }
  if (!v.is_float) v.d = static_cast<double>(v.i);
  return v;
}

}  // namespace nhmd::io
