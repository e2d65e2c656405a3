#pragma once
/// @file byte_io.h
/// Little-endian fixed-width field writer and bounds-checked reader used by the tile and
/// container codecs. Internal to nav::format.
///
/// The reader never reads past its span and never trusts a count: callers ask
/// canRead(count, elementBytes) before they allocate. Once a read fails the reader stays failed
/// and every later read returns zero, so a codec can read a whole record and check failed() once.
///
/// Threading: a writer or reader is used by one thread; the bytes they wrap are not shared.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "nav/format/geometry.h"

namespace nav::detail {

static_assert(std::endian::native == std::endian::little, "byte_io assumes a little-endian host");

/// Appends little-endian fields to a byte vector.
class ByteWriter {
 public:
  /// Appends a u8.
  void u8(uint8_t v) { bytes_.push_back(v); }
  /// Appends a u16.
  void u16(uint16_t v) { raw(&v, sizeof v); }
  /// Appends a u32.
  void u32(uint32_t v) { raw(&v, sizeof v); }
  /// Appends a u64.
  void u64(uint64_t v) { raw(&v, sizeof v); }
  /// Appends an i32 (two's complement).
  void i32(int32_t v) { raw(&v, sizeof v); }
  /// Appends an IEEE-754 binary32.
  void f32(float v) { raw(&v, sizeof v); }
  /// Appends x, y, z as three f32.
  void vec3(const Vec3& v) { f32(v.x); f32(v.y); f32(v.z); }
  /// Appends min then max as six f32.
  void aabb(const Aabb& box) { vec3(box.min); vec3(box.max); }
  /// Appends raw bytes.
  void bytes(std::span<const uint8_t> data) { bytes_.insert(bytes_.end(), data.begin(), data.end()); }
  /// Appends `text` zero-padded to exactly `width` bytes (text must be shorter than width).
  void fixedString(const std::string& text, size_t width) {
    size_t start = bytes_.size();
    bytes_.resize(start + width, 0);
    std::memcpy(bytes_.data() + start, text.data(), std::min(text.size(), width));
  }
  /// Bytes written so far.
  size_t size() const { return bytes_.size(); }
  /// Overwrites a u32 written earlier at `offset`.
  void patchU32(size_t offset, uint32_t v) { std::memcpy(bytes_.data() + offset, &v, sizeof v); }
  /// The bytes written so far.
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  /// Moves the bytes out.
  std::vector<uint8_t> take() { return std::move(bytes_); }

 private:
  void raw(const void* data, size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
  }
  std::vector<uint8_t> bytes_;
};

/// Reads little-endian fields from a span, bounds-checked; sticky failure.
class ByteReader {
 public:
  /// Reads from `bytes`, starting at offset 0.
  explicit ByteReader(std::span<const uint8_t> bytes) : bytes_(bytes) {}

  /// Reads a u8 (0 after a failure).
  uint8_t u8() { return read<uint8_t>(); }
  /// Reads a u16.
  uint16_t u16() { return read<uint16_t>(); }
  /// Reads a u32.
  uint32_t u32() { return read<uint32_t>(); }
  /// Reads a u64.
  uint64_t u64() { return read<uint64_t>(); }
  /// Reads an i32.
  int32_t i32() { return read<int32_t>(); }
  /// Reads an f32.
  float f32() { return read<float>(); }
  /// Reads three f32.
  Vec3 vec3() {
    Vec3 v;
    v.x = f32();
    v.y = f32();
    v.z = f32();
    return v;
  }
  /// Reads six f32 (min then max).
  Aabb aabb() {
    Aabb box;
    box.min = vec3();
    box.max = vec3();
    return box;
  }
  /// Reads a zero-padded string field of `width` bytes (up to the first zero byte).
  std::string fixedString(size_t width) {
    if (!canRead(width, 1)) {
      failed_ = true;
      return {};
    }
    const char* start = reinterpret_cast<const char*>(bytes_.data() + offset_);
    size_t length = strnlen(start, width);
    offset_ += width;
    return std::string(start, length);
  }

  /// True when `count` elements of `elementBytes` each fit in the remaining bytes (no overflow).
  bool canRead(uint64_t count, uint64_t elementBytes) const {
    if (failed_) return false;
    uint64_t remainingBytes = bytes_.size() - offset_;
    return elementBytes == 0 || count <= remainingBytes / elementBytes;
  }
  /// Marks the reader failed (e.g. a count did not fit).
  void fail() { failed_ = true; }
  /// True once any read ran past the end.
  bool failed() const { return failed_; }
  /// Current offset, bytes from the start.
  size_t offset() const { return offset_; }
  /// Bytes not yet read.
  size_t remaining() const { return bytes_.size() - offset_; }

 private:
  template <class T>
  T read() {
    T value{};
    if (failed_ || remaining() < sizeof(T)) {
      failed_ = true;
      return value;
    }
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }

  std::span<const uint8_t> bytes_;
  size_t offset_ = 0;
  bool failed_ = false;
};

}  // namespace nav::detail
