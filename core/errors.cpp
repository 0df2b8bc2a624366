#include "core/errors.hpp"

#include <cstdint>
#include <cstdio>

#include "core/text.hpp"

namespace skyherd {
namespace {

std::string location(const std::string& file, int line, int column) {
  std::string out = printable(file);
  if (line > 0) out += ":" + std::to_string(line);
  if (line > 0 && column > 0) out += ":" + std::to_string(column);
  return out;
}

std::string formatted(const std::string& where, const std::string& key, const std::string& problem,
                      const std::string& allowed) {
  std::string out = where;
  if (!key.empty()) out += (out.empty() ? "" : ": ") + excerpt(key);
  if (!problem.empty()) out += (out.empty() ? "" : ": ") + problem;
  if (!allowed.empty()) out += " (" + allowed + ")";
  return out;
}

}  // namespace

InputError::InputError(std::string file, int line, int column, std::string key,
                       std::string problem, std::string allowed)
    : std::runtime_error(formatted(location(file, line, column), key, problem, allowed)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      problem_(std::move(problem)),
      allowed_(std::move(allowed)) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), problem_(message) {}

std::string InputError::format() const { return what(); }

std::string InputError::message() const { return formatted("", key_, problem_, allowed_); }

namespace {

// At most max_chars characters of text, escaped; then "... (N characters)".
std::string shown(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0, i = 0;
  while (i < text.size()) {
    const Utf8Char ch = decode_utf8(text, i);
    const std::size_t len = ch.length == 0 ? 1 : ch.length;
    if (chars < max_chars) {
      if (ch.length > 0 && ch.code >= 0x20 && ch.code != 0x7F && is_printable(ch.code)) {
        out.append(text.substr(i, len));
      } else {
        for (std::size_t k = i; k < i + len; ++k) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(text[k]));
          out += buf;
        }
      }
    }
    ++chars;
    i += len;
  }
  if (chars > max_chars) out += "... (" + std::to_string(chars) + " characters)";
  return out;
}

}  // namespace

std::string excerpt(std::string_view text) { return shown(text, 60); }

std::string printable(std::string_view text) { return shown(text, SIZE_MAX); }

}  // namespace skyherd
