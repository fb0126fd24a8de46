// Number and text formatting shared by the report writers (scenario_report*.cpp, report_*.cpp):
// one way to print a metric, so report.md, JUnit messages and regression messages agree.
//
//   format_number(0.712345) == "0.7123";  format_number(1500) == "1500";
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "common/xml_escape.hpp"

namespace icub::scenarios::detail {

// Up to 4 significant digits after the decimal point for small values, integers without a
// fraction; "nan"/"inf" for non-finite values.
inline std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[64];
  if (value == std::floor(value) && std::fabs(value) < 1e15) {
    std::snprintf(text, sizeof(text), "%.0f", value);
  } else {
    std::snprintf(text, sizeof(text), "%.4g", value);
  }
  return text;
}

// OpenCV's Hershey fonts draw ASCII only: UTF-8 arrows and signs the runner's texts use are
// spelled out, any other non-ASCII character becomes '?'.
inline std::string ascii(const std::string& text) {
  static const std::pair<const char*, const char*> kSpelled[] = {
      {"→", "->"}, {"←", "<-"}, {"±", "+-"}, {"×", "x"},   {"≥", ">="},  {"≤", "<="},
      {"−", "-"},  {"–", "-"},  {"—", "-"},  {"…", "..."}, {"°", " deg"}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      out += text[i++];
      continue;
    }
    bool spelled = false;
    for (const auto& [utf8, replacement] : kSpelled) {
      const std::size_t n = std::char_traits<char>::length(utf8);
      if (text.compare(i, n, utf8) == 0) {
        out += replacement;
        i += n;
        spelled = true;
        break;
      }
    }
    if (spelled) continue;
    out += '?';  // skip the whole UTF-8 sequence
    ++i;
    while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
  }
  return out;
}

// Tick positions between lo and hi at a "nice" step (1, 2 or 5 × 10^k), about `count` of them.
inline std::vector<double> nice_ticks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || count < 1) return {lo};
  const double raw = (hi - lo) / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

// The five XML specials escaped, forbidden control characters dropped (common/xml_escape.hpp).
using icub::xml_escape;

}  // namespace icub::scenarios::detail
