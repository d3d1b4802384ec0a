#pragma once
// Names of an enum's values, kept next to the enum: one table gives its to_string and its parse
// (for the command line, the YAML readers and the Python module alike).
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace gridnav {

template <class E, size_t N>
using EnumNames = std::array<std::pair<E, const char*>, N>;

/// "a, b or c": the names as an error message lists them.
template <class E, size_t N>
std::string enum_choices(const EnumNames<E, N>& names) {
  std::string out;
  for (size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? " or " : ", ";
    out += names[i].second;
  }
  return out;
}

/// The name of e ("" when the table lacks it).
template <class E, size_t N>
const char* enum_name(const EnumNames<E, N>& names, E e) {
  for (const auto& [value, name] : names) {
    if (value == e) return name;
  }
  return "";
}

/// The value named `text`; throws std::invalid_argument "<what> must be a, b or c, got 'text'"
/// (`what`: the key or flag, if any).
template <class E, size_t N>
E enum_parse(const EnumNames<E, N>& names, std::string_view text, const std::string& what = "") {
  for (const auto& [value, name] : names) {
    if (text == name) return value;
  }
  std::string shown(text.substr(0, 40));
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  throw std::invalid_argument((what.empty() ? "" : what + " ") + "must be " + enum_choices(names) +
                              ", got '" + shown + "'");
}

}  // namespace gridnav
