#pragma once
/// @file json_value.h
/// Internal: a small strict JSON reader (RFC 8259) for the runtime's own text inputs (point
/// graphs), so that the library a game links needs no JSON library. Numbers are doubles; strings
/// keep their escapes decoded as UTF-8; nesting is limited to kMaxJsonDepth and the input to
/// kMaxJsonBytes. Errors say what and where (byte offset, line and column).
///
/// Threading: pure functions and plain values.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "nav/format/result.h"

namespace nav::runtime::json {

/// Deepest nesting of arrays and objects accepted.
inline constexpr int kMaxJsonDepth = 64;
/// Largest input accepted, bytes.
inline constexpr size_t kMaxJsonBytes = 256u << 20;

struct Member;

/// One JSON value.
struct Value {
  enum class Kind : uint8_t { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;       ///< what it is
  bool boolean = false;         ///< Bool
  double number = 0;            ///< Number
  std::string text;             ///< String
  std::vector<Value> items;     ///< Array
  std::vector<Member> members;  ///< Object, in order (a repeated key is an error)
  size_t offset = 0;            ///< byte offset of its first character in the input

  /// The member `key` of an object, or null when absent (or not an object).
  const Value* find(std::string_view key) const;
};

/// One member of an object.
struct Member {
  std::string name;  ///< its key
  Value value;       ///< its value
};

/// Parses `text` as one JSON value (whitespace around it allowed, nothing else). The error
/// message reads "line L, column C: what is wrong".
Result<Value> parse(std::string_view text);

/// "line L, column C" of byte `offset` of `text`.
std::string positionOf(std::string_view text, size_t offset);

}  // namespace nav::runtime::json
