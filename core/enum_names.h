// Strict string round trip for enum classes, used by configs, logs and test names. Specialise
// EnumNames<E> with a `static constexpr std::array<std::pair<E, std::string_view>, N> kNames`.
// An unknown string is an error that lists the valid values.
#pragma once

#include <string>
#include <string_view>

namespace riskplan {

template <class E>
struct EnumNames;

template <class E>
std::string_view EnumToString(E value) {
  for (const auto& [v, name] : EnumNames<E>::kNames) {
    if (v == value) return name;
  }
  return "<invalid>";
}

template <class E>
std::string EnumValidValues() {
  std::string out;
  for (const auto& [v, name] : EnumNames<E>::kNames) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

// Parses `text`; on failure writes "unknown <what> 'text' (valid: a, b, c)" into *error.
template <class E>
bool EnumFromString(std::string_view text, E* value, std::string* error,
                    std::string_view what = "value") {
  for (const auto& [v, name] : EnumNames<E>::kNames) {
    if (name == text) {
      *value = v;
      return true;
    }
  }
  if (error != nullptr) {
    *error = "unknown " + std::string(what) + " '" + std::string(text) +
             "' (valid: " + EnumValidValues<E>() + ")";
  }
  return false;
}

}  // namespace riskplan
