#pragma once
// The replay page: one self-contained HTML file that plays an episode trace back (play and
// pause, a time slider, speed, layers, the v and omega plots with a cursor). Nothing is fetched
// when it is viewed.
#include <string>

namespace gridnav::report {

/// The page for a trace (the JSON of trace_json; record_search adds the expanded nodes and the
/// rollouts layers). Throws std::invalid_argument when the text is not a gridnav trace.
std::string replay_html(const std::string& trace_json_text);

/// Writes replay_html(trace) to `out_path`; std::runtime_error when it cannot be written.
void write_replay(const std::string& trace_json_text, const std::string& out_path);

}  // namespace gridnav::report
