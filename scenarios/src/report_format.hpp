// Number and text formatting shared by the report writers (scenario_report*.cpp, report_*.cpp):
// one way to print a metric, so report.md, JUnit messages and regression messages agree.
//
//   format_number(0.712345) == "0.7123";  format_number(1500) == "1500";
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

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

}  // namespace icub::scenarios::detail
