/// @file json_value.cpp
/// The strict JSON reader of json_value.h: recursive descent over the bytes, one function per
/// grammar rule, every failure an error naming the position.

#include "json_value.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace nav::runtime::json {

namespace {

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  Result<Value> document() {
    Value value;
    skipSpace();
    if (!parseValue(value, 0)) return failure();
    skipSpace();
    if (pos_ != text_.size()) {
      fail("unexpected text after the JSON value");
      return failure();
    }
    return value;
  }

 private:
  Error failure() const { return makeError(ErrorKind::InvalidInput, positionOf(text_, errorAt_) + ": " + error_); }

  bool fail(const std::string& message) {
    if (error_.empty()) {
      error_ = message;
      errorAt_ = pos_;
    }
    return false;
  }

  void skipSpace() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
  }

  bool literal(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) return fail("unknown literal (expected a JSON value)");
    pos_ += word.size();
    return true;
  }

  bool parseValue(Value& out, int depth) {
    if (depth > kMaxJsonDepth) return fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    if (pos_ >= text_.size()) return fail("unexpected end of the text (expected a JSON value)");
    out.offset = pos_;
    switch (text_[pos_]) {
      case '{':
        return parseObject(out, depth);
      case '[':
        return parseArray(out, depth);
      case '"':
        out.kind = Value::Kind::String;
        return parseString(out.text);
      case 't':
        out.kind = Value::Kind::Bool;
        out.boolean = true;
        return literal("true");
      case 'f':
        out.kind = Value::Kind::Bool;
        out.boolean = false;
        return literal("false");
      case 'n':
        out.kind = Value::Kind::Null;
        return literal("null");
      default:
        out.kind = Value::Kind::Number;
        return parseNumber(out.number);
    }
  }

  bool parseArray(Value& out, int depth) {
    out.kind = Value::Kind::Array;
    ++pos_;  // '['
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == ']') {
      ++pos_;
      return true;
    }
    while (true) {
      out.items.emplace_back();
      skipSpace();
      if (!parseValue(out.items.back(), depth + 1)) return false;
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < text_.size() && text_[pos_] == ']') {
        ++pos_;
        return true;
      }
      return fail("expected ',' or ']' in an array");
    }
  }

  bool parseObject(Value& out, int depth) {
    out.kind = Value::Kind::Object;
    ++pos_;  // '{'
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == '}') {
      ++pos_;
      return true;
    }
    while (true) {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '"') return fail("expected a member name in double quotes");
      const size_t keyAt = pos_;
      std::string key;
      if (!parseString(key)) return false;
      if (out.find(key) != nullptr) {
        pos_ = keyAt;
        return fail("member \"" + key + "\" appears twice");
      }
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] != ':') return fail("expected ':' after a member name");
      ++pos_;
      skipSpace();
      out.members.push_back(Member{std::move(key), Value{}});
      if (!parseValue(out.members.back().value, depth + 1)) return false;
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < text_.size() && text_[pos_] == '}') {
        ++pos_;
        return true;
      }
      return fail("expected ',' or '}' in an object");
    }
  }

  bool hexDigits(uint32_t& code) {
    if (pos_ + 4 > text_.size()) return fail("a \\u escape needs four hex digits");
    code = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = text_[pos_++];
      code <<= 4;
      if (c >= '0' && c <= '9') code |= static_cast<uint32_t>(c - '0');
      else if (c >= 'a' && c <= 'f') code |= static_cast<uint32_t>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') code |= static_cast<uint32_t>(c - 'A' + 10);
      else return fail("a \\u escape needs four hex digits");
    }
    return true;
  }

  static void appendUtf8(std::string& out, uint32_t code) {
    if (code < 0x80) {
      out.push_back(static_cast<char>(code));
    } else if (code < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (code >> 6)));
      out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
    } else if (code < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (code >> 12)));
      out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (code >> 18)));
      out.push_back(static_cast<char>(0x80 | ((code >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
    }
  }

  bool escape(std::string& out) {
    if (pos_ >= text_.size()) return fail("unterminated string");
    const char c = text_[pos_++];
    switch (c) {
      case '"':
        out.push_back('"');
        return true;
      case '\\':
        out.push_back('\\');
        return true;
      case '/':
        out.push_back('/');
        return true;
      case 'b':
        out.push_back('\b');
        return true;
      case 'f':
        out.push_back('\f');
        return true;
      case 'n':
        out.push_back('\n');
        return true;
      case 'r':
        out.push_back('\r');
        return true;
      case 't':
        out.push_back('\t');
        return true;
      case 'u': {
        uint32_t code = 0;
        if (!hexDigits(code)) return false;
        if (code >= 0xD800 && code <= 0xDBFF) {  // a surrogate pair
          uint32_t low = 0;
          if (text_.substr(pos_, 2) != "\\u") return fail("a high surrogate needs a low one");
          pos_ += 2;
          if (!hexDigits(low)) return false;
          if (low < 0xDC00 || low > 0xDFFF) return fail("a high surrogate needs a low one");
          code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
        } else if (code >= 0xDC00 && code <= 0xDFFF) {
          return fail("a low surrogate without a high one");
        }
        appendUtf8(out, code);
        return true;
      }
      default:
        --pos_;
        return fail("unknown escape in a string");
    }
  }

  bool parseString(std::string& out) {
    ++pos_;  // '"'
    while (pos_ < text_.size()) {
      const auto c = static_cast<unsigned char>(text_[pos_]);
      if (c == '"') {
        ++pos_;
        return true;
      }
      if (c < 0x20) return fail("a control character inside a string");
      ++pos_;
      if (c == '\\') {
        if (!escape(out)) return false;
      } else {
        out.push_back(static_cast<char>(c));
      }
    }
    return fail("unterminated string");
  }

  bool digits() {
    const size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
    return pos_ > start;
  }

  bool parseNumber(double& out) {
    const size_t start = pos_;
    if (pos_ < text_.size() && text_[pos_] == '-') ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '0') {
      ++pos_;
    } else if (!digits()) {
      pos_ = start;
      return fail("expected a JSON value");
    }
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      if (!digits()) return fail("a number needs digits after '.'");
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (!digits()) return fail("a number needs digits in its exponent");
    }
    const std::string number(text_.substr(start, pos_ - start));
    out = std::strtod(number.c_str(), nullptr);
    if (!std::isfinite(out)) {
      pos_ = start;
      return fail("number " + number + " is out of range");
    }
    return true;
  }

  std::string_view text_;
  size_t pos_ = 0;
  std::string error_;
  size_t errorAt_ = 0;
};

}  // namespace

const Value* Value::find(std::string_view key) const {
  for (const Member& member : members) {
    if (member.name == key) return &member.value;
  }
  return nullptr;
}

Result<Value> parse(std::string_view text) {
  if (text.size() > kMaxJsonBytes) {
    return makeError(ErrorKind::Limit, "larger than " + std::to_string(kMaxJsonBytes >> 20) + " MiB");
  }
  try {
    return Parser(text).document();
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "out of memory");
  }
}

std::string positionOf(std::string_view text, size_t offset) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace nav::runtime::json
