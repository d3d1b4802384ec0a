#pragma once
// Pictures of an episode trace with Cairo: PNG or SVG, anti-aliased, axes in metres, a legend.
#include <string>

namespace gridnav::report {

struct RenderOptions {
  int width_px = 900;        // of the whole picture (the legend takes 190 px on the right); the
                             // height follows the map's aspect
  std::string title;         // empty: the trace's scenario name
};

/// Draws a trace (the JSON of trace_json) to `out_path`, PNG or SVG by its extension: known
/// obstacles black, unknown ones gray, movers' tracks red (dashed) with their positions at the
/// end, the first plan blue with its jump points purple, replans cyan, the driven trajectory
/// green, replan points magenta, start green and goal blue. Throws std::invalid_argument for a
/// trace that is not one (naming the field) or an unknown extension, std::runtime_error when the
/// file cannot be written.
void render_trace(const std::string& trace_json_text, const std::string& out_path,
                  const RenderOptions& options = {});

}  // namespace gridnav::report
