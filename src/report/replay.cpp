#include "gridnav/report/replay.hpp"

#include "gridnav/core/atomic_file.hpp"
#include "trace_reading.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

namespace gridnav::report {
namespace {

constexpr std::string_view kPage =
#include "replay_page.inc"
    ;
constexpr std::string_view kSlot = "/*GRIDNAV_TRACE*/";

// Numbers to 4 decimals (0.1 mm, 0.0001 rad/s): the page draws pixels, and a long run's trace
// shrinks to about a third.
void round_numbers(nlohmann::json& j) {
  if (j.is_number_float()) {
    j = std::round(j.get<double>() * 1e4) / 1e4;
  } else if (j.is_array() || j.is_object()) {
    for (auto& e : j) round_numbers(e);
  }
}

}  // namespace

std::string replay_html(const std::string& trace_json_text) {
  nlohmann::json t = detail::parse_trace(trace_json_text);
  // Compared as JSON: a "format" that is no string is no trace (value() would throw its type_error).
  if (!t.is_object() || !t.contains("format") || t.at("format") != "gridnav-trace-1") {
    throw std::invalid_argument("not a gridnav trace: expected \"format\": \"gridnav-trace-1\"");
  }
  for (const char* field : {"world", "trace", "plans", "start", "goal"}) {
    if (!t.contains(field))
      throw std::invalid_argument(std::string("not a gridnav trace: no \"") + field + "\"");
  }
  // In a <script> element "</script" or "<!--" would end or change it; '<' only occurs inside
  // JSON strings, where \u003c means the same.
  // The page opens on the occupied area [cells], found here by the rule `--crop` draws with.
  const detail::CellView v = detail::reading_trace([&] { return detail::trace_view(t); });
  round_numbers(t);
  t["view"] = {v.x0, v.y0, v.x1, v.y1};
  std::string json = t.dump();
  std::string safe;
  safe.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  const size_t at = kPage.find(kSlot);
  if (at == std::string_view::npos) throw std::logic_error("the replay page has no slot for the trace");
  std::string page;
  page.reserve(kPage.size() + safe.size());
  page.append(kPage.substr(0, at)).append(safe).append(kPage.substr(at + kSlot.size()));
  return page;
}

void write_replay(const std::string& trace_json_text, const std::string& out_path) {
  write_file_atomic(out_path, replay_html(trace_json_text));
}

}  // namespace gridnav::report
