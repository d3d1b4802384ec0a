#pragma once
// The paper report's number formats and small helpers (src/paper only).
#include <fmt/core.h>

#include <filesystem>
#include <string>
#include <vector>

#include "gridnav/report/tables.hpp"

namespace gridnav::paper::detail {

using Csv = report::CsvTable;

inline std::string md_table(const std::vector<std::string>& header,
                            const std::vector<std::vector<std::string>>& rows) {
  return report::markdown_table(header, rows);
}

/// [%] 100 (1 - after / before); 0 when before is not positive.
inline double reduction(double before, double after) {
  return before > 0.0 ? 100.0 * (1.0 - after / before) : 0.0;
}

inline std::string f1(double v) { return fmt::format("{:.1f}", v); }
inline std::string f2(double v) { return fmt::format("{:.2f}", v); }
inline std::string f3(double v) { return fmt::format("{:.3f}", v); }
inline std::string pct(double v) { return fmt::format("{:.1f}%", v); }
inline std::string signed_pct(double v) { return fmt::format("{:+.2f}%", v); }

/// "a, b, c" from the parts.
inline std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i > 0 ? ", " : "") + parts[i];
  return s;
}

/// Both a PNG (for the report) and an SVG of each picture: draw(path) for dir/stem.png and .svg.
template <class Draw>
void both_formats(const std::filesystem::path& dir, const std::string& stem, Draw&& draw) {
  draw((dir / (stem + ".png")).string());
  draw((dir / (stem + ".svg")).string());
}

}  // namespace gridnav::paper::detail
