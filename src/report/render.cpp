#include "gridnav/report/render.hpp"

#include "gridnav/core/atomic_file.hpp"
#include "gridnav/core/footprint.hpp"

#include "trace_reading.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gridnav::report {
namespace {

constexpr double kPi = std::numbers::pi;

struct Rgb {
  double r, g, b;
};
constexpr Rgb kBlack{0, 0, 0}, kGray{0.6, 0.6, 0.6}, kRed{0.85, 0.1, 0.1}, kBlue{0.1, 0.25, 0.9},
    kCyan{0.1, 0.7, 0.8}, kPurple{0.55, 0.1, 0.65}, kGreen{0.0, 0.6, 0.15}, kMagenta{0.9, 0.0, 0.75},
    kYellow{1.0, 0.82, 0.0}, kOrange{0.95, 0.45, 0.0};

void colour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

// World metres to picture pixels (y up in the world, down in the picture). (ox, oy) is the
// grid's origin, (vx, vy) the lower left corner of what is shown (the origin, or a crop's).
struct Frame {
  double ox, oy, vx, vy, scale, left, top, height_px;
  double px(double x) const { return left + (x - vx) * scale; }
  double py(double y) const { return top + height_px - (y - vy) * scale; }
};

// The picture's file: a PNG image surface or an SVG surface, written by finish().
class Canvas {
 public:
  // Drawn into a temporary file beside `path`, renamed over it by finish() (a failed picture
  // leaves the old one).
  Canvas(const std::string& path, int width_px, double height_px) : path_(path), file_(path) {
    png_ = extension(path) == "png";
    // A tall world at a large width: bounded (4 bytes a pixel in memory).
    constexpr double kMaxPixels = 5e7;
    if (!(double(width_px) * height_px <= kMaxPixels)) {
      throw std::invalid_argument(path + ": the picture would be " + std::to_string(width_px) + " x " +
                                  std::to_string(int64_t(height_px)) +
                                  " px; at most 50 million (a smaller --width)");
    }
    surface_.reset(png_ ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, int(height_px))
                        : cairo_svg_surface_create(file_.temp_path().c_str(), width_px, height_px));
    if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error(path + ": cannot create the picture (" +
                               cairo_status_to_string(cairo_surface_status(surface_.get())) + ")");
    }
    cr_.reset(cairo_create(surface_.get()));
    cairo_set_source_rgb(cr_.get(), 1, 1, 1);
    cairo_paint(cr_.get());
  }
  cairo_t* cr() { return cr_.get(); }
  void finish() {
    cairo_surface_flush(surface_.get());
    cairo_status_t status = CAIRO_STATUS_SUCCESS;
    if (png_) {
      status = cairo_surface_write_to_png(surface_.get(), file_.temp_path().c_str());
    } else {
      cairo_surface_finish(surface_.get());
      status = cairo_surface_status(surface_.get());
    }
    if (status != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error(path_ + ": cannot write the picture (" + cairo_status_to_string(status) + ")");
    }
    file_.commit();
  }
  /// "png" or "svg"; throws std::invalid_argument for anything else.
  static std::string extension(const std::string& path) {
    const auto dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    if (ext != "png" && ext != "svg") {
      throw std::invalid_argument(path + ": the picture must be .png or .svg");
    }
    return ext;
  }

 private:
  std::string path_;
  AtomicOutput file_;  // before surface_: an SVG surface destroyed unfinished writes into it first
  bool png_ = true;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_{nullptr,
                                                                              &cairo_surface_destroy};
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr_{nullptr, &cairo_destroy};
};

void check_options(const std::string& out_path, const RenderOptions& o) {
  Canvas::extension(out_path);
  if (o.width_px < 200 || o.width_px > 20000) {
    throw std::invalid_argument("the picture width must be 200..20000 px, got " + std::to_string(o.width_px));
  }
}

// The map's place in a picture `width_px` wide: margins, the legend on the right.
struct MapLayout {
  Frame frame;
  double width_px, height_px, ww, wh;
};
MapLayout map_layout(double ox, double oy, double ww, double wh, int width_px, const char* what) {
  if (!(ww > 0.0 && wh > 0.0 && std::isfinite(ww) && std::isfinite(wh))) {
    throw std::invalid_argument(std::string(what) + ": the world's size must be positive");
  }
  const double left = 60, right = 190, top = 36, bottom = 48;
  const double scale = (double(width_px) - left - right) / ww;
  const double map_h = wh * scale;
  const double height = std::ceil(map_h + top + bottom);
  if (height > 40000)
    throw std::invalid_argument(std::string(what) + ": the world is too tall for this width");
  return {{ox, oy, ox, oy, scale, left, top, map_h}, double(width_px), height, ww, wh};
}

// The layout of the cells `v` of a grid at origin (ox, oy) with cells of `res` metres.
MapLayout view_layout(double ox, double oy, double res, const detail::CellView& v, int width_px,
                      const char* what) {
  MapLayout m =
      map_layout(ox + v.x0 * res, oy + v.y0 * res, (v.x1 - v.x0) * res, (v.y1 - v.y0) * res, width_px, what);
  m.frame.ox = ox;
  m.frame.oy = oy;
  return m;
}

// Drawing within the map's rectangle only (a crop's outside is not shown).
void clip_to_map(cairo_t* cr, const MapLayout& m) {
  const Frame& f = m.frame;
  cairo_rectangle(cr, f.left, f.top, m.ww * f.scale, m.wh * f.scale);
  cairo_clip(cr);
}

double nice_step(double span, double ticks = 8.0) {
  const double raw = span / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::round(v * 1000.0) / 1000.0 + 0.0);  // no "-0"
  return buf;
}

// Text centred under (x, y), or ending left of it and centred on y.
void label(cairo_t* cr, double x, double y, const std::string& text, bool below) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_move_to(cr, below ? x - e.width / 2 : x - e.width - 6, below ? y + e.height + 6 : y + e.height / 2);
  cairo_show_text(cr, text.c_str());
}

// Strokes the line through `items`, each an [x, y] pair or (with `xy`) any element it reads.
template <class Items, class Xy>
void polyline(cairo_t* cr, const Frame& f, const Items& items, Xy xy) {
  bool first = true;
  for (const auto& item : items) {
    const auto [wx, wy] = xy(item);
    const double x = f.px(wx), y = f.py(wy);
    if (first) {
      cairo_move_to(cr, x, y);
      first = false;
    } else {
      cairo_line_to(cr, x, y);
    }
  }
  cairo_stroke(cr);
}

void polyline(cairo_t* cr, const Frame& f, const nlohmann::json& points) {
  polyline(cr, f, points, [](const nlohmann::json& q) {
    return std::pair{q.at(0).get<double>(), q.at(1).get<double>()};
  });
}

void disc(cairo_t* cr, double x, double y, double radius_px) {
  cairo_arc(cr, x, y, radius_px, 0, 2 * kPi);
  cairo_fill(cr);
}

// The path of a polygon robot's outline placed at `pose`.
void footprint_at(cairo_t* cr, const Frame& f, const Footprint& robot, Pose2D pose) {
  std::vector<Point2D> placed;
  robot.place(pose, placed);
  cairo_move_to(cr, f.px(placed[0].x), f.py(placed[0].y));
  for (size_t i = 1; i < placed.size(); ++i) cairo_line_to(cr, f.px(placed[i].x), f.py(placed[i].y));
  cairo_close_path(cr);
}

// A polygon robot: filled at the start, outlined along the trajectory each time it has moved its
// own size (whether the footprint fits the gaps it drove through), and at the end.
void draw_footprints(cairo_t* cr, const Frame& f, const Footprint& robot, const nlohmann::json& start,
                     const nlohmann::json& trace) {
  const double yaw = start.size() > 2 ? start.at(2).get<double>() : 0.0;
  Pose2D last{start.at(0).get<double>(), start.at(1).get<double>(), yaw};
  footprint_at(cr, f, robot, last);
  cairo_fill(cr);
  cairo_set_line_width(cr, 1.0);
  const double spacing = 2.0 * robot.circumscribed_radius();
  for (size_t i = 0; i < trace.size(); ++i) {
    const nlohmann::json& s = trace[i];
    const Pose2D p{s.at("x").get<double>(), s.at("y").get<double>(), s.at("yaw").get<double>()};
    if (std::hypot(p.x - last.x, p.y - last.y) < spacing && i + 1 < trace.size()) continue;
    footprint_at(cr, f, robot, p);
    last = p;
  }
  cairo_stroke(cr);
}

// The map's outline and its axes in metres, ticks at a round step.
void draw_axes(cairo_t* cr, const MapLayout& m) {
  const Frame& f = m.frame;
  cairo_set_line_width(cr, 1.0);
  colour(cr, kBlack);
  cairo_rectangle(cr, f.px(f.vx), f.py(f.vy + m.wh), m.ww * f.scale, m.wh * f.scale);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11.0);
  const double step = nice_step(std::max(m.ww, m.wh));
  for (double x = std::ceil(f.vx / step) * step; x <= f.vx + m.ww + 1e-9; x += step) {
    cairo_move_to(cr, f.px(x), f.py(f.vy));
    cairo_line_to(cr, f.px(x), f.py(f.vy) + 4);
    cairo_stroke(cr);
    label(cr, f.px(x), f.py(f.vy), number(x), true);
  }
  for (double y = std::ceil(f.vy / step) * step; y <= f.vy + m.wh + 1e-9; y += step) {
    cairo_move_to(cr, f.px(f.vx), f.py(y));
    cairo_line_to(cr, f.px(f.vx) - 4, f.py(y));
    cairo_stroke(cr);
    label(cr, f.px(f.vx), f.py(y), number(y), false);
  }
  label(cr, f.px(f.vx + m.ww / 2), m.height_px - 22, "x [m]", true);
  cairo_move_to(cr, 8, f.py(f.vy + m.wh / 2));
  cairo_save(cr);
  cairo_rotate(cr, -kPi / 2);
  cairo_show_text(cr, "y [m]");
  cairo_restore(cr);
}

void draw_title(cairo_t* cr, double x, const std::string& title) {
  colour(cr, kBlack);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 14.0);
  cairo_move_to(cr, x, 24);
  cairo_show_text(cr, title.c_str());
}

struct LegendEntry {
  Rgb c;
  const char* text;
};

// A boxed legend, its top right corner at (right, top).
void draw_legend(cairo_t* cr, double right, double top, const std::vector<LegendEntry>& entries) {
  cairo_set_font_size(cr, 11.0);
  cairo_set_line_width(cr, 1.0);
  const double lw = 150, lh = 16.0 * double(entries.size()) + 8;
  const double lx = right - lw, ly = top;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, lx, ly, lw, lh);
  cairo_fill(cr);
  colour(cr, kBlack);
  cairo_rectangle(cr, lx, ly, lw, lh);
  cairo_stroke(cr);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = ly + 12 + 16.0 * double(i);
    colour(cr, entries[i].c);
    cairo_rectangle(cr, lx + 8, y - 8, 14, 10);
    cairo_fill(cr);
    colour(cr, kBlack);
    cairo_move_to(cr, lx + 28, y + 1);
    cairo_show_text(cr, entries[i].text);
  }
}

// ---- traces -------------------------------------------------------------------------------

// The known obstacles black, the unknown ones gray.
void draw_trace_cells(cairo_t* cr, const nlohmann::json& w, const Frame& f) {
  const double res = w.at("resolution").get<double>();
  auto cells = [&](const nlohmann::json& list, Rgb c) {
    colour(cr, c);
    for (const auto& cell : list) {
      const double x = f.ox + cell.at(0).get<double>() * res, y = f.oy + cell.at(1).get<double>() * res;
      cairo_rectangle(cr, f.px(x), f.py(y + res), res * f.scale, res * f.scale);
    }
    cairo_fill(cr);
  };
  cells(w.at("known_cells"), kBlack);
  cells(w.at("unknown_cells"), kGray);
}

// Movers: their tracks dashed, their bodies where the trace ends.
void draw_trace_movers(cairo_t* cr, const nlohmann::json& t, const Frame& f) {
  const nlohmann::json& movers = t.at("world").at("movers");
  const nlohmann::json& trace = t.at("trace");
  const double dashes[] = {6.0, 4.0};
  cairo_set_line_width(cr, 1.5);
  for (const auto& mv : movers) {
    colour(cr, kRed, 0.8);
    cairo_set_dash(cr, dashes, 2, 0.0);
    nlohmann::json track = mv.at("waypoints");
    if (mv.value("loop", false) && !track.empty()) track.push_back(track.front());
    polyline(cr, f, track);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  if (!trace.empty()) {
    const nlohmann::json& at_end = trace.back().at("movers");
    for (size_t k = 0; k < movers.size() && k < at_end.size(); ++k) {
      const auto& mv = movers[k];
      const double x = at_end[k].at(0).get<double>(), y = at_end[k].at(1).get<double>();
      colour(cr, kRed, 0.85);
      if (mv.at("shape").get<std::string>() == "box") {
        const double hx = mv.at("half_extent").at(0).get<double>(),
                     hy = mv.at("half_extent").at(1).get<double>();
        cairo_rectangle(cr, f.px(x - hx), f.py(y + hy), 2 * hx * f.scale, 2 * hy * f.scale);
        cairo_fill(cr);
      } else {
        disc(cr, f.px(x), f.py(y), mv.at("radius").get<double>() * f.scale);
      }
    }
  }
}

// Plans: the first blue with its jump points, replans cyan.
void draw_trace_plans(cairo_t* cr, const nlohmann::json& t, const Frame& f) {
  const double res = t.at("world").at("resolution").get<double>();
  const nlohmann::json& plans = t.at("plans");
  for (size_t i = plans.size(); i-- > 0;) {
    colour(cr, i == 0 ? kBlue : kCyan, i == 0 ? 0.9 : 0.6);
    cairo_set_line_width(cr, i == 0 ? 1.6 : 1.0);
    polyline(cr, f, plans[i].at("reference"));
  }
  if (!plans.empty()) {
    colour(cr, kPurple);
    for (const auto& c : plans[0].at("jump_points")) {
      const double x = f.ox + (c.at(0).get<double>() + 0.5) * res,
                   y = f.oy + (c.at(1).get<double>() + 0.5) * res;
      disc(cr, f.px(x), f.py(y), 3.0);
    }
  }
}

// The trajectory green, the replan points on it magenta.
void draw_trace_path(cairo_t* cr, const nlohmann::json& trace, const Frame& f) {
  colour(cr, kGreen);
  cairo_set_line_width(cr, 2.5);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  polyline(cr, f, trace, [](const nlohmann::json& s) {
    return std::pair{s.at("x").get<double>(), s.at("y").get<double>()};
  });
  colour(cr, kMagenta);
  cairo_set_line_width(cr, 1.5);
  for (const auto& s : trace) {
    if (!s.contains("replan")) continue;
    const double x = f.px(s.at("x").get<double>()), y = f.py(s.at("y").get<double>());
    cairo_move_to(cr, x - 4, y - 4);
    cairo_line_to(cr, x + 4, y + 4);
    cairo_move_to(cr, x - 4, y + 4);
    cairo_line_to(cr, x + 4, y - 4);
  }
  cairo_stroke(cr);
}

// The start (the robot's outline along the way for a polygon robot) and the goal.
void draw_trace_ends(cairo_t* cr, const nlohmann::json& t, const Frame& f) {
  const nlohmann::json& trace = t.at("trace");
  const nlohmann::json& start = t.at("start");
  const nlohmann::json& goal = t.at("goal");
  const Footprint robot = detail::robot_outline(t);
  const double mark = std::max(4.0, robot.inscribed_radius() * f.scale);
  colour(cr, kGreen);
  if (robot.is_disc()) {
    disc(cr, f.px(start.at(0).get<double>()), f.py(start.at(1).get<double>()), mark);
  } else {
    draw_footprints(cr, f, robot, start, trace);
  }
  colour(cr, kBlue);
  disc(cr, f.px(goal.at(0).get<double>()), f.py(goal.at(1).get<double>()), mark);
}

void draw_trace(cairo_t* cr, const nlohmann::json& t, const RenderOptions& o, const MapLayout& m) {
  const Frame& f = m.frame;
  cairo_save(cr);
  clip_to_map(cr, m);
  draw_trace_cells(cr, t.at("world"), f);
  draw_trace_movers(cr, t, f);
  draw_trace_plans(cr, t, f);
  draw_trace_path(cr, t.at("trace"), f);
  draw_trace_ends(cr, t, f);
  cairo_restore(cr);
  draw_axes(cr, m);
  draw_title(cr, f.left, o.title.empty() ? t.value("scenario", std::string("trace")) : o.title);
  draw_legend(cr, m.width_px - 20, f.top,
              {{kBlack, "obstacle"},
               {kGray, "unknown obstacle"},
               {kRed, "mover"},
               {kBlue, "first plan (B-spline)"},
               {kPurple, "jump point"},
               {kCyan, "replan"},
               {kGreen, "trajectory"},
               {kMagenta, "replan point"}});
}

}  // namespace

void render_trace(const std::string& trace_json_text, const std::string& out_path, const RenderOptions& o) {
  check_options(out_path, o);
  const nlohmann::json t = detail::parse_trace(trace_json_text);
  detail::reading_trace([&] {
    const nlohmann::json& w = t.at("world");
    const double res = w.at("resolution").get<double>();
    const auto width = w.at("width").get<int32_t>(), height = w.at("height").get<int32_t>();
    const detail::CellView v = o.crop ? detail::trace_view(t) : detail::CellView{0, 0, width, height};
    const MapLayout m = view_layout(w.at("origin").at(0).get<double>(), w.at("origin").at(1).get<double>(),
                                    res, v, o.width_px, "trace");
    Canvas canvas(out_path, o.width_px, m.height_px);
    draw_trace(canvas.cr(), t, o, m);
    canvas.finish();
  });
}

// ---- plans --------------------------------------------------------------------------------

namespace {

// The cells a plan picture shows: all, or with o.crop the occupied area.
detail::CellView plan_view(const PlanPicture& p, const RenderOptions& o) {
  const Grid& g = *p.map;
  if (!o.crop) return {0, 0, g.width(), g.height()};
  std::vector<Cell> keep{p.start, p.goal};
  for (const auto* list : {&p.expanded, &p.jump_points, &p.path})
    keep.insert(keep.end(), list->begin(), list->end());
  return detail::occupied_view(
      g.width(), g.height(), [&](int32_t x, int32_t y) { return !g.blocked(x, y); }, keep);
}

// The expanded nodes yellow under the obstacles, the blocked cells of the view black as runs of
// a row.
void draw_plan_cells(cairo_t* cr, const PlanPicture& p, const Frame& f, const detail::CellView& v) {
  const Grid& g = *p.map;
  const double res = p.resolution;
  auto cell_rect = [&](int32_t x0, int32_t x1, int32_t y) {  // cells [x0, x1) of row y
    cairo_rectangle(cr, f.px(f.ox + x0 * res), f.py(f.oy + (y + 1) * res), (x1 - x0) * res * f.scale,
                    res * f.scale);
  };
  colour(cr, kYellow);
  for (const Cell c : p.expanded) cell_rect(c.x, c.x + 1, c.y);
  cairo_fill(cr);
  colour(cr, kBlack);
  for (int32_t y = v.y0; y < v.y1; ++y) {
    for (int32_t x = v.x0; x < v.x1;) {
      if (!g.blocked(x, y)) {
        ++x;
        continue;
      }
      int32_t end = x;
      while (end < v.x1 && g.blocked(end, y)) ++end;
      cell_rect(x, end, y);
      x = end;
    }
  }
  cairo_fill(cr);
}

// The jump points' line and dots, the raw path, the curve, the start and the goal.
void draw_plan_lines(cairo_t* cr, const PlanPicture& p, const Frame& f) {
  const double res = p.resolution;
  auto centre = [&](Cell c) { return std::pair{f.ox + (c.x + 0.5) * res, f.oy + (c.y + 0.5) * res}; };
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // Widest first: the jump points' line, the raw path over it (both show where they run
  // together), the curve over both.
  colour(cr, kPurple, 0.55);
  cairo_set_line_width(cr, 6.0);
  polyline(cr, f, p.jump_points, centre);
  colour(cr, kRed);
  cairo_set_line_width(cr, 2.5);
  polyline(cr, f, p.path, centre);
  colour(cr, kOrange);
  cairo_set_line_width(cr, 2.0);
  polyline(cr, f, p.curve, [](Point2D q) { return std::pair{q.x, q.y}; });
  colour(cr, kPurple);
  const double dot = std::clamp(0.35 * res * f.scale, 2.5, 5.0);
  for (const Cell c : p.jump_points) {
    const auto [x, y] = centre(c);
    disc(cr, f.px(x), f.py(y), dot);
  }
  const double mark = std::clamp(0.6 * res * f.scale, 4.0, 9.0);
  colour(cr, kGreen);
  disc(cr, f.px(centre(p.start).first), f.py(centre(p.start).second), mark);
  colour(cr, kBlue);
  disc(cr, f.px(centre(p.goal).first), f.py(centre(p.goal).second), mark);
}

}  // namespace

void render_plan(const PlanPicture& p, const std::string& out_path, const RenderOptions& o) {
  check_options(out_path, o);
  if (p.map == nullptr || p.map->empty()) throw std::invalid_argument("render_plan: no map");
  if (!(p.resolution > 0.0 && std::isfinite(p.resolution))) {
    throw std::invalid_argument("render_plan: the resolution must be positive");
  }
  const detail::CellView v = plan_view(p, o);
  const MapLayout m = view_layout(p.origin.x, p.origin.y, p.resolution, v, o.width_px, "plan");
  const Frame& f = m.frame;
  Canvas canvas(out_path, o.width_px, m.height_px);
  cairo_t* cr = canvas.cr();
  cairo_save(cr);
  clip_to_map(cr, m);
  draw_plan_cells(cr, p, f, v);
  draw_plan_lines(cr, p, f);
  cairo_restore(cr);
  draw_axes(cr, m);
  draw_title(cr, f.left, o.title.empty() ? "plan" : o.title);
  // The legend lists what is drawn.
  std::vector<LegendEntry> legend{{kBlack, "obstacle"}};
  if (!p.expanded.empty()) legend.push_back({kYellow, "expanded node"});
  if (!p.jump_points.empty()) legend.push_back({kPurple, "jump points and line"});
  if (!p.path.empty()) legend.push_back({kRed, "raw path"});
  if (!p.curve.empty()) legend.push_back({kOrange, "B-spline"});
  legend.push_back({kGreen, "start"});
  legend.push_back({kBlue, "goal"});
  draw_legend(cr, m.width_px - 20, f.top, legend);
  canvas.finish();
}

// ---- velocity profiles --------------------------------------------------------------------

namespace {

// A trace's velocities over time, and the same scenario's without movers (empty if not in it).
struct VelocitySeries {
  std::vector<double> ts, vs, ws;     // the run
  std::vector<double> ts0, vs0, ws0;  // without movers
};

VelocitySeries read_velocities(const nlohmann::json& t) {
  VelocitySeries s;
  for (const auto& q : t.at("trace")) {
    s.ts.push_back(q.at("t").get<double>());
    s.vs.push_back(q.at("v").get<double>());
    s.ws.push_back(q.at("omega").get<double>());
  }
  if (t.contains("without_movers")) {
    for (const auto& q : t.at("without_movers")) {
      s.ts0.push_back(q.at(0).get<double>());
      s.vs0.push_back(q.at(1).get<double>());
      s.ws0.push_back(q.at(2).get<double>());
    }
  }
  return s;
}

// The velocity picture's layout: two panels over the run's time, the encounters shaded.
struct VelocityChart {
  cairo_t* cr;
  const std::vector<Encounter>& encounters;
  double left = 70, right = 30, top = 40, panel = 190, gap = 56;
  double pw = 0.0, t_end = 1.0;  // the panels' width [px], the time they end at [s]

  double px(double t) const { return left + t / t_end * pw; }
  // [px] the height of value v in a panel from y0 showing lo .. hi.
  double py(double y0, double lo, double hi, double v) const {
    return y0 + panel - (v - lo) / (hi - lo) * panel;
  }

  // One curve over time, clamped into the panel.
  void curve(double y0, double lo, double hi, const std::vector<double>& times,
             const std::vector<double>& values) const {
    for (size_t i = 0; i < values.size(); ++i) {
      const double x = px(std::min(times[i], t_end));
      const double y = py(y0, lo, hi, std::clamp(values[i], lo, hi));
      if (i == 0) {
        cairo_move_to(cr, x, y);
      } else {
        cairo_line_to(cr, x, y);
      }
    }
    cairo_stroke(cr);
  }

  // The frame, the value ticks and the time ticks, and the panel's name.
  void frame(double y0, double lo, double hi, const std::string& name) const {
    auto py = [&](double v) { return this->py(y0, lo, hi, v); };
    colour(cr, kBlack);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, left, y0, pw, panel);
    cairo_stroke(cr);
    cairo_set_font_size(cr, 11.0);
    const double step = nice_step(hi - lo, 5.0);
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9; v += step) {
      cairo_move_to(cr, left, py(v));
      cairo_line_to(cr, left - 4, py(v));
      cairo_stroke(cr);
      label(cr, left, py(v), number(v), false);
    }
    const double tstep = nice_step(t_end, 10.0);
    for (double tt = 0.0; tt <= t_end + 1e-9; tt += tstep) {
      cairo_move_to(cr, px(tt), y0 + panel);
      cairo_line_to(cr, px(tt), y0 + panel + 4);
      cairo_stroke(cr);
      label(cr, px(tt), y0 + panel, number(tt), true);
    }
    cairo_move_to(cr, 12, y0 + panel / 2 + 30);
    cairo_save(cr);
    cairo_rotate(cr, -kPi / 2);
    cairo_show_text(cr, name.c_str());
    cairo_restore(cr);
  }

  // One panel: shaded encounters, the zero line, the run without movers dashed, the curve.
  void draw_panel(double y0, const std::vector<double>& ts, const std::vector<double>& ys,
                  const std::vector<double>& ts0, const std::vector<double>& alone, double lo, double hi,
                  Rgb c, const std::string& name) const {
    for (const Encounter& e : encounters) {
      colour(cr, kRed, 0.13);
      cairo_rectangle(cr, px(e.t_begin), y0, std::max(1.0, px(e.t_end) - px(e.t_begin)), panel);
      cairo_fill(cr);
    }
    if (lo < 0.0 && hi > 0.0) {
      const double y = py(y0, lo, hi, 0.0);
      colour(cr, kGray);
      cairo_set_line_width(cr, 0.8);
      cairo_move_to(cr, left, y);
      cairo_line_to(cr, left + pw, y);
      cairo_stroke(cr);
    }
    if (!alone.empty()) {
      const double dash[] = {5.0, 3.0};
      colour(cr, kGray);
      cairo_set_line_width(cr, 1.2);
      cairo_set_dash(cr, dash, 2, 0.0);
      curve(y0, lo, hi, ts0, alone);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    colour(cr, c);
    cairo_set_line_width(cr, 1.8);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    curve(y0, lo, hi, ts, ys);
    frame(y0, lo, hi, name);
  }

  // Each encounter labelled above the top panel's shading, inside the panel, on the first row
  // where it overwrites no other label.
  void label_encounters() const {
    cairo_set_font_size(cr, 10.0);
    colour(cr, kRed);
    std::vector<double> row_end;  // per text row: where its last label ends
    for (const Encounter& e : encounters) {
      std::string text = "mover " + std::to_string(e.mover + 1);
      if (e.slowed) text += ": slows";
      if (e.steered) text += e.slowed ? ", steers" : ": steers";
      cairo_text_extents_t ext;
      cairo_text_extents(cr, text.c_str(), &ext);
      const double x = std::min(px(e.t_begin) + 2, left + pw - ext.x_advance - 2);
      size_t row = 0;
      while (row < row_end.size() && row_end[row] > x - 4) ++row;
      if (row == row_end.size()) row_end.push_back(0.0);
      row_end[row] = x + ext.x_advance;
      cairo_move_to(cr, x, top + 12 + 12.0 * double(row));
      cairo_show_text(cr, text.c_str());
    }
  }
};

}  // namespace

void render_velocity(const std::string& trace_json_text, const std::string& out_path,
                     const RenderOptions& o) {
  check_options(out_path, o);
  const nlohmann::json t = detail::parse_trace(trace_json_text);
  detail::reading_trace([&] {
    const VelocitySeries s = read_velocities(t);
    const std::vector<Encounter> enc = detail::encounters_of(t, 2.0);
    VelocityChart c{nullptr, enc};
    Canvas canvas(out_path, o.width_px, c.top + 2 * c.panel + c.gap + 48);
    c.cr = canvas.cr();
    cairo_select_font_face(c.cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    c.pw = o.width_px - c.left - c.right;
    c.t_end = s.ts.empty() ? 1.0 : std::max(s.ts.back(), 1e-3);
    double v_hi = 0.1, v_lo = 0.0, w_hi = 0.1;
    for (size_t i = 0; i < s.vs.size(); ++i) {
      v_hi = std::max(v_hi, s.vs[i]);
      v_lo = std::min(v_lo, s.vs[i]);
      w_hi = std::max(w_hi, std::abs(s.ws[i]));
    }
    c.draw_panel(c.top, s.ts, s.vs, s.ts0, s.vs0, v_lo, v_hi * 1.15, kBlue, "v [m/s]");
    c.draw_panel(c.top + c.panel + c.gap, s.ts, s.ws, s.ts0, s.ws0, -w_hi * 1.15, w_hi * 1.15, kPurple,
                 "omega [rad/s]");
    if (!s.ts0.empty()) {
      cairo_set_font_size(c.cr, 10.0);
      colour(c.cr, kGray);
      cairo_move_to(c.cr, c.left + c.pw - 150, c.top - 6);
      cairo_show_text(c.cr, "dashed: the run without movers");
    }
    c.label_encounters();
    colour(c.cr, kBlack);
    cairo_set_font_size(c.cr, 11.0);
    label(c.cr, c.left + c.pw / 2, c.top + 2 * c.panel + c.gap + 18, "t [s]", true);
    draw_title(c.cr, c.left,
               (o.title.empty() ? t.value("scenario", std::string("trace")) : o.title) +
                   ": velocities (shaded: a mover within 2 m)");
    canvas.finish();
  });
}

namespace {

// A panel's data range, widened a little (and to a span when all points agree).
struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void pad() {
    const double span = hi - lo, m = span > 0.0 ? 0.06 * span : std::max(1e-3, 0.05 * std::abs(hi));
    lo -= m;
    hi += m;
  }
};

constexpr Rgb kPalette[] = {{0.85, 0.1, 0.1}, {0.1, 0.25, 0.9}, {0.0, 0.6, 0.15},  {0.55, 0.1, 0.65},
                            {0.9, 0.5, 0.0},  {0.1, 0.7, 0.8},  {0.5, 0.35, 0.15}, {0.9, 0.0, 0.75},
                            {0.4, 0.4, 0.4},  {0.6, 0.7, 0.0},  {0.0, 0.35, 0.4},  {0.0, 0.0, 0.0}};

void draw_chart_panel(cairo_t* cr, const ChartPanel& p, double left, double top, double w, double h) {
  Range xs, ys;
  for (const ChartCurve& c : p.curves) {
    for (const Point2D q : c.points) {
      xs.add(q.x);
      ys.add(q.y);
    }
  }
  if (xs.lo > xs.hi) xs = {0.0, 1.0};
  if (ys.lo > ys.hi) ys = {0.0, 1.0};
  xs.pad();
  ys.pad();
  auto px = [&](double x) { return left + (x - xs.lo) / (xs.hi - xs.lo) * w; };
  auto py = [&](double y) { return top + h - (y - ys.lo) / (ys.hi - ys.lo) * h; };
  cairo_set_font_size(cr, 10.0);
  for (size_t i = 0; i < p.curves.size(); ++i) {
    const ChartCurve& c = p.curves[i];
    colour(cr, kPalette[i]);
    cairo_set_line_width(cr, 1.6);
    for (size_t k = 0; k < c.points.size(); ++k) {
      const double x = px(c.points[k].x), y = py(c.points[k].y);
      if (k == 0) {
        cairo_move_to(cr, x, y);
      } else {
        cairo_line_to(cr, x, y);
      }
    }
    cairo_stroke(cr);
    for (size_t k = 0; k < c.points.size(); ++k) {
      const double x = px(c.points[k].x), y = py(c.points[k].y);
      disc(cr, x, y, 2.6);
      if (k < c.labels.size() && !c.labels[k].empty()) {
        cairo_move_to(cr, x + 4, y - 4);
        cairo_show_text(cr, c.labels[k].c_str());
      }
    }
  }
  colour(cr, kBlack);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, w, h);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 11.0);
  const double ystep = nice_step(ys.hi - ys.lo, 6.0), xstep = nice_step(xs.hi - xs.lo, 5.0);
  for (double v = std::ceil(ys.lo / ystep) * ystep; v <= ys.hi + 1e-12; v += ystep) {
    cairo_move_to(cr, left, py(v));
    cairo_line_to(cr, left - 4, py(v));
    cairo_stroke(cr);
    label(cr, left, py(v), number(v), false);
  }
  for (double v = std::ceil(xs.lo / xstep) * xstep; v <= xs.hi + 1e-12; v += xstep) {
    cairo_move_to(cr, px(v), top + h);
    cairo_line_to(cr, px(v), top + h + 4);
    cairo_stroke(cr);
    label(cr, px(v), top + h, number(v), true);
  }
  label(cr, left + w / 2, top + h + 18, p.x_axis, true);
  cairo_move_to(cr, left - 52, top + h / 2 + 40);
  cairo_save(cr);
  cairo_rotate(cr, -kPi / 2);
  cairo_show_text(cr, p.y_axis.c_str());
  cairo_restore(cr);
}

}  // namespace

void render_chart(const std::vector<ChartPanel>& panels, const std::string& out_path,
                  const RenderOptions& o) {
  check_options(out_path, o);
  if (panels.empty()) throw std::invalid_argument("a chart needs a panel");
  for (const ChartPanel& p : panels) {
    if (p.curves.size() > std::size(kPalette))
      throw std::invalid_argument("a chart panel draws at most 12 curves");
    for (const ChartCurve& c : p.curves) {
      for (const Point2D q : c.points) {
        if (!std::isfinite(q.x) || !std::isfinite(q.y))
          throw std::invalid_argument("chart curve " + c.name + ": a point is not finite");
      }
    }
  }
  const double left = 70, gap = 80, right = 190, top = 40, panel_h = 300, bottom = 56;
  const double n = double(panels.size());
  const double w = (double(o.width_px) - left - right - gap * (n - 1)) / n;
  if (w < 80) throw std::invalid_argument("the picture is too narrow for its panels (a larger --width)");
  Canvas canvas(out_path, o.width_px, top + panel_h + bottom);
  cairo_t* cr = canvas.cr();
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  for (size_t i = 0; i < panels.size(); ++i)
    draw_chart_panel(cr, panels[i], left + double(i) * (w + gap), top, w, panel_h);
  std::vector<LegendEntry> legend;
  for (size_t i = 0; i < panels.front().curves.size(); ++i)
    legend.push_back({kPalette[i], panels.front().curves[i].name.c_str()});
  draw_legend(cr, double(o.width_px) - 10, top, legend);
  draw_title(cr, left, o.title);
  canvas.finish();
}

}  // namespace gridnav::report
