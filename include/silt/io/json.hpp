// SPDX-License-Identifier: MIT
/// @file
/// A small insertion-ordered JSON object writer (summary.json and similar). silt reads no JSON:
/// scripts read summary.json with Python's json module, the tests with CMake's string(JSON).
#pragma once

#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace silt::io {

namespace detail {

/// Appends value as a JSON number: the shortest text that reads back to the same value
/// (std::to_chars, at most 17 significant digits for double); NaN and infinities as null.
template <class T>
void append_json_number(std::string& out, T value) {
  if constexpr (std::floating_point<T>) {
    if (!std::isfinite(value)) {
      out += "null";
      return;
    }
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

/// Appends text as a quoted JSON string, escaping '"', '\\' and control characters.
inline void append_json_string(std::string& out, std::string_view text) {
  constexpr std::string_view hex = "0123456789abcdef";
  out += '"';
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += "\\u00";
          out += hex[static_cast<unsigned char>(c) >> 4];
          out += hex[static_cast<unsigned char>(c) & 15];
        } else {
          out += c;  // UTF-8 passes through unchanged
        }
    }
  }
  out += '"';
}

/// Character types are not numbers here: set("k", 'a') would otherwise write 97.
template <class T>
concept JsonInteger = std::integral<T> && !std::same_as<T, bool> && !std::same_as<T, char> &&
                      !std::same_as<T, wchar_t> && !std::same_as<T, char8_t> &&
                      !std::same_as<T, char16_t> && !std::same_as<T, char32_t>;

}  // namespace detail

/// A JSON object whose members keep the order in which they were first set. Setting a key again
/// replaces its value in place. dump() writes it pretty-printed with a 2-space indent.
class JsonObject {
 public:
  /// Sets key to true or false.
  template <class T>
  requires std::same_as<T, bool> JsonObject& set(std::string key, T value) {
    return set_text(std::move(key), value ? "true" : "false");
  }
  /// Sets key to an integer, written exactly.
  template <detail::JsonInteger T>
  JsonObject& set(std::string key, T value) {
    std::string text;
    detail::append_json_number(text, value);
    return set_text(std::move(key), std::move(text));
  }
  /// Sets key to a floating-point number (round-trip exact; NaN and infinities become null).
  template <std::floating_point T>
  JsonObject& set(std::string key, T value) {
    std::string text;
    detail::append_json_number(text, value);
    return set_text(std::move(key), std::move(text));
  }
  /// Sets key to a string (std::string, const char*, std::string_view).
  JsonObject& set(std::string key, std::string_view value) {
    std::string text;
    detail::append_json_string(text, value);
    return set_text(std::move(key), std::move(text));
  }
  /// Sets key to a nested object.
  JsonObject& set(std::string key, JsonObject value) {
    Member& member = find_or_add(std::move(key));
    member.text.clear();
    member.object.assign(1, std::move(value));
    return *this;
  }
  /// Sets key to an array of numbers, written on one line.
  JsonObject& set(std::string key, std::span<const double> values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i > 0) text += ", ";
      detail::append_json_number(text, values[i]);
    }
    text += ']';
    return set_text(std::move(key), std::move(text));
  }
  /// Sets key to an array of numbers (also accepts a braced list).
  JsonObject& set(std::string key, const std::vector<double>& values) {
    return set(std::move(key), std::span<const double>(values));
  }

  /// Whether key has been set.
  [[nodiscard]] bool contains(std::string_view key) const {
    for (const Member& member : members_) {
      if (member.key == key) return true;
    }
    return false;
  }
  /// Number of members.
  [[nodiscard]] std::size_t size() const { return members_.size(); }

  /// The object as pretty-printed JSON text with a trailing newline.
  [[nodiscard]] std::string dump() const {
    std::string out;
    dump_to(out, 0);
    out += '\n';
    return out;
  }

 private:
  struct Member {
    std::string key;
    std::string text;                // the value's JSON text, unless object holds one
    std::vector<JsonObject> object;  // a nested object (size 1), or empty
  };

  Member& find_or_add(std::string key) {
    for (Member& member : members_) {
      if (member.key == key) return member;
    }
    return members_.emplace_back(Member{std::move(key), {}, {}});
  }
  JsonObject& set_text(std::string key, std::string text) {
    Member& member = find_or_add(std::move(key));
    member.text = std::move(text);
    member.object.clear();
    return *this;
  }
  void dump_to(std::string& out, std::size_t indent) const {
    if (members_.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    for (std::size_t i = 0; i < members_.size(); ++i) {
      out.append(indent + 2, ' ');
      detail::append_json_string(out, members_[i].key);
      out += ": ";
      if (members_[i].object.empty()) {
        out += members_[i].text;
      } else {
        members_[i].object.front().dump_to(out, indent + 2);
      }
      out += i + 1 < members_.size() ? ",\n" : "\n";
    }
    out.append(indent, ' ');
    out += '}';
  }

  std::vector<Member> members_;
};

}  // namespace silt::io
