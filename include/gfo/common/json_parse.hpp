// JSON read from outside, parsed with a bounded nesting depth.
//
// nlohmann::json parses iteratively, but copying, comparing and dumping a value recurse once per
// level, so a file nested 100000 deep (200 KB of '[') overflows the stack long after it was
// read. Every file, journal line and request body we read goes through parse_json, which refuses
// such input before parsing it. What gfobench writes is nested at most 6 deep (results.json:
// trials, a trial, its trace, a point); kMaxJsonDepth leaves room for hand-written machine
// descriptions and campaign fields.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gfo {

inline constexpr std::size_t kMaxJsonDepth = 64;

// Not valid JSON, a number beyond a double (1e999), or nested deeper than kMaxJsonDepth; the
// message says which and where, without nlohmann's "[json.exception...]" prefix.
struct JsonParseError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The deepest nesting of arrays and objects in `text`, stopping early once above `limit`
// (brackets inside strings do not count). Returns the byte offset where `limit` was passed, or
// npos when it never was.
inline std::size_t json_depth_exceeded_at(std::string_view text, std::size_t limit) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character, a quote included, is part of the string
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

// `text` parsed; JsonParseError otherwise.
inline nlohmann::json parse_json(std::string_view text) {
  if (const auto at = json_depth_exceeded_at(text, kMaxJsonDepth); at != std::string_view::npos)
    throw JsonParseError("nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " arrays or objects (at byte " + std::to_string(at + 1) +
                         "); expected at most " + std::to_string(kMaxJsonDepth) + " levels");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    // parse_error, and out_of_range for a number beyond a double such as 1e999.
    std::string message = error.what();
    if (message.rfind("[json.exception.", 0) == 0) {
      const auto space = message.find("] ");
      if (space != std::string::npos) message = message.substr(space + 2);
    }
    throw JsonParseError(message);
  }
}

}  // namespace gfo
