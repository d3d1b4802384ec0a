#pragma once
// Pictures with Cairo (PNG or SVG by the file's extension, anti-aliased, axes in metres, a
// legend): an episode trace, a plan with its search, and the velocity profile of an episode.
#include <string>
#include <vector>

#include "gridnav/core/grid.hpp"
#include "gridnav/core/types.hpp"
#include "gridnav/report/encounters.hpp"

namespace gridnav::report {

struct RenderOptions {
  int width_px = 900;  // of the whole picture (the legend takes 190 px on the right); the
                       // height follows the map's aspect
  std::string title;   // empty: the trace's scenario name
  /// Show only the occupied area: the free cells' bounding box (with the start, goal, path and
  /// searched cells, and a trace's poses), one cell of margin; for ROS maps whose wide unknown
  /// margins are read as obstacles.
  bool crop = false;
};

/// Draws a trace (the JSON of trace_json) to `out_path`, PNG or SVG by its extension: known
/// obstacles black, unknown ones gray, movers' tracks red (dashed) with their positions at the
/// end, the first plan blue with its jump points purple, replans cyan, the driven trajectory
/// green, replan points magenta, start green and goal blue. Throws std::invalid_argument for a
/// trace that is not one (naming the field) or an unknown extension, std::runtime_error when the
/// file cannot be written.
void render_trace(const std::string& trace_json_text, const std::string& out_path,
                  const RenderOptions& options = {});

/// One global plan and its search, for the paper's Figures 5-7.
struct PlanPicture {
  const Grid* map = nullptr;  // blocked cells drawn black (the map, not its inflation)
  double resolution = 1.0;    // [m / cell]
  Point2D origin;             // [m] of cell (0, 0)'s corner
  Cell start, goal;
  std::vector<Cell> expanded;     // yellow
  std::vector<Cell> jump_points;  // purple dots and the line through them
  std::vector<Cell> path;         // the raw path, every cell (red, through cell centres, over that line)
  std::vector<Point2D> curve;     // the B-spline [m] (orange: the goal is blue)
};

/// Draws a plan: obstacles black, expanded nodes yellow, the jump points purple with their line,
/// the raw path red over it, the B-spline orange, start green, goal blue; the legend lists only
/// what is drawn. Same errors as render_trace (std::invalid_argument
/// for a missing map or a bad extension).
void render_plan(const PlanPicture& picture, const std::string& out_path, const RenderOptions& options = {});

/// Linear and angular velocity over time (the paper's Figure 10) in two panels, the mover
/// encounters shaded and labelled ("slows", "steers"). Same errors as render_trace.
void render_velocity(const std::string& trace_json_text, const std::string& out_path,
                     const RenderOptions& options = {});

/// One curve of a chart: its points in order, each optionally labelled (e.g. the parameter).
struct ChartCurve {
  std::string name;
  std::vector<Point2D> points;
  std::vector<std::string> labels;  // empty, or one per point ("" for none)
};

/// One panel of a chart: its axes' names and its curves.
struct ChartPanel {
  std::string x_axis, y_axis;
  std::vector<ChartCurve> curves;
};

/// Panels side by side, each curve a line with a marker at every point and its labels beside
/// them, in a colour of its own, one legend of the curves' names (taken from the first panel:
/// the panels draw the same curves). Same errors as render_trace; std::invalid_argument for no
/// panel, a point that is not finite, or more than 12 curves.
void render_chart(const std::vector<ChartPanel>& panels, const std::string& out_path,
                  const RenderOptions& options);

}  // namespace gridnav::report
