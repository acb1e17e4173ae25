// A whole string read as one finite number, for flags that take numbers.
#pragma once

#include <cmath>
#include <optional>
#include <string>

namespace wedge {

/// `text` as a finite double when all of it is one number ("0.25", "1e-3"); nullopt for
/// anything else ("", "2cm", "nan", "inf", "1,2").
inline std::optional<double> finite_number(const std::string& text) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace wedge
