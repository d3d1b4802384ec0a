#include "gridnav/report/render.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <nlohmann/json.hpp>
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
    kCyan{0.1, 0.7, 0.8}, kPurple{0.55, 0.1, 0.65}, kGreen{0.0, 0.6, 0.15}, kMagenta{0.9, 0.0, 0.75};

// World metres to picture pixels (y up in the world, down in the picture).
struct Frame {
  double ox, oy, scale, left, top, height_px;
  double px(double x) const { return left + (x - ox) * scale; }
  double py(double y) const { return top + height_px - (y - oy) * scale; }
};

void colour(cairo_t* cr, Rgb c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

double nice_step(double span) {
  const double raw = span / 8.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

// Strokes the line through `items`, each an [x, y] pair or (with `xy`) any element it reads.
template <class Xy>
void polyline(cairo_t* cr, const Frame& f, const nlohmann::json& items, Xy xy) {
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

void draw(cairo_t* cr, const nlohmann::json& t, const RenderOptions& o, double width_px,
          double height_px, const Frame& f) {
  const nlohmann::json& w = t.at("world");
  const double res = w.at("resolution").get<double>();
  const double ww = w.at("width").get<double>() * res, wh = w.at("height").get<double>() * res;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  // The map: free white, obstacles as cells.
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
  cairo_set_line_width(cr, 1.0);
  colour(cr, kBlack);
  cairo_rectangle(cr, f.px(f.ox), f.py(f.oy + wh), ww * f.scale, wh * f.scale);
  cairo_stroke(cr);
  // Movers: their tracks dashed, their bodies where the trace ends.
  const nlohmann::json& movers = w.at("movers");
  const nlohmann::json& trace = t.at("trace");
  const double dashes[] = {6.0, 4.0};
  cairo_set_line_width(cr, 1.5);
  for (const auto& m : movers) {
    colour(cr, kRed, 0.8);
    cairo_set_dash(cr, dashes, 2, 0.0);
    nlohmann::json track = m.at("waypoints");
    if (m.value("loop", false) && !track.empty()) track.push_back(track.front());
    polyline(cr, f, track);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  if (!trace.empty()) {
    const nlohmann::json& at_end = trace.back().at("movers");
    for (size_t k = 0; k < movers.size() && k < at_end.size(); ++k) {
      const auto& m = movers[k];
      const double x = at_end[k].at(0).get<double>(), y = at_end[k].at(1).get<double>();
      colour(cr, kRed, 0.85);
      if (m.at("shape").get<std::string>() == "box") {
        const double hx = m.at("half_extent").at(0).get<double>(), hy = m.at("half_extent").at(1).get<double>();
        cairo_rectangle(cr, f.px(x - hx), f.py(y + hy), 2 * hx * f.scale, 2 * hy * f.scale);
      } else {
        cairo_arc(cr, f.px(x), f.py(y), m.at("radius").get<double>() * f.scale, 0, 2 * kPi);
      }
      cairo_fill(cr);
    }
  }
  // Plans: the first blue with its jump points, replans cyan.
  const nlohmann::json& plans = t.at("plans");
  for (size_t i = plans.size(); i-- > 0;) {
    colour(cr, i == 0 ? kBlue : kCyan, i == 0 ? 0.9 : 0.6);
    cairo_set_line_width(cr, i == 0 ? 1.6 : 1.0);
    polyline(cr, f, plans[i].at("reference"));
  }
  if (!plans.empty()) {
    colour(cr, kPurple);
    for (const auto& c : plans[0].at("jump_points")) {
      const double x = f.ox + (c.at(0).get<double>() + 0.5) * res, y = f.oy + (c.at(1).get<double>() + 0.5) * res;
      cairo_arc(cr, f.px(x), f.py(y), 3.0, 0, 2 * kPi);
      cairo_fill(cr);
    }
  }
  // The trajectory, the replans on it, start and goal.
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
  const nlohmann::json& start = t.at("start");
  const nlohmann::json& goal = t.at("goal");
  const double mark = std::max(4.0, t.value("robot_radius", 0.3) * f.scale);
  colour(cr, kGreen);
  cairo_arc(cr, f.px(start.at(0).get<double>()), f.py(start.at(1).get<double>()), mark, 0, 2 * kPi);
  cairo_fill(cr);
  colour(cr, kBlue);
  cairo_arc(cr, f.px(goal.at(0).get<double>()), f.py(goal.at(1).get<double>()), mark, 0, 2 * kPi);
  cairo_fill(cr);
  // Axes in metres.
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11.0);
  colour(cr, kBlack);
  cairo_set_line_width(cr, 1.0);
  const double step = nice_step(std::max(ww, wh));
  auto label = [&](double x, double y, const std::string& text, bool centre) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    cairo_move_to(cr, centre ? x - e.width / 2 : x - e.width - 6, centre ? y + e.height + 6 : y + e.height / 2);
    cairo_show_text(cr, text.c_str());
  };
  auto fmt_m = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::round(v * 1000.0) / 1000.0);
    return std::string(buf);
  };
  for (double x = std::ceil(f.ox / step) * step; x <= f.ox + ww + 1e-9; x += step) {
    cairo_move_to(cr, f.px(x), f.py(f.oy));
    cairo_line_to(cr, f.px(x), f.py(f.oy) + 4);
    cairo_stroke(cr);
    label(f.px(x), f.py(f.oy), fmt_m(x), true);
  }
  for (double y = std::ceil(f.oy / step) * step; y <= f.oy + wh + 1e-9; y += step) {
    cairo_move_to(cr, f.px(f.ox), f.py(y));
    cairo_line_to(cr, f.px(f.ox) - 4, f.py(y));
    cairo_stroke(cr);
    label(f.px(f.ox), f.py(y), fmt_m(y), false);
  }
  label(f.px(f.ox + ww / 2), height_px - 22, "x [m]", true);
  cairo_move_to(cr, 8, f.py(f.oy + wh / 2));
  cairo_save(cr);
  cairo_rotate(cr, -kPi / 2);
  cairo_show_text(cr, "y [m]");
  cairo_restore(cr);
  // Title and legend.
  cairo_set_font_size(cr, 14.0);
  const std::string title = o.title.empty() ? t.value("scenario", std::string("trace")) : o.title;
  cairo_move_to(cr, f.left, 24);
  cairo_show_text(cr, title.c_str());
  struct Entry {
    Rgb c;
    const char* text;
  };
  const std::vector<Entry> entries{{kBlack, "obstacle"},  {kGray, "unknown obstacle"},
                                   {kRed, "mover"},       {kBlue, "first plan (B-spline)"},
                                   {kPurple, "jump point"}, {kCyan, "replan"},
                                   {kGreen, "trajectory"},  {kMagenta, "replan point"}};
  cairo_set_font_size(cr, 11.0);
  const double lw = 150, lh = 16.0 * double(entries.size()) + 8;
  const double lx = width_px - lw - 20, ly = f.top;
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

}  // namespace

void render_trace(const std::string& trace_json_text, const std::string& out_path,
                  const RenderOptions& o) {
  const auto dot = out_path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : out_path.substr(dot + 1);
  if (ext != "png" && ext != "svg") {
    throw std::invalid_argument(out_path + ": the picture must be .png or .svg");
  }
  if (o.width_px < 200 || o.width_px > 20000) {
    throw std::invalid_argument("the picture width must be 200..20000 px, got " + std::to_string(o.width_px));
  }
  nlohmann::json t;
  try {
    t = nlohmann::json::parse(trace_json_text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a trace (JSON): ") + e.what());
  }
  try {
    const nlohmann::json& w = t.at("world");
    const double res = w.at("resolution").get<double>();
    const double ww = w.at("width").get<double>() * res, wh = w.at("height").get<double>() * res;
    if (!(ww > 0.0 && wh > 0.0 && std::isfinite(ww) && std::isfinite(wh))) {
      throw std::invalid_argument("trace: the world's size must be positive");
    }
    const double left = 60, right = 190, top = 36, bottom = 48;  // the legend on the right
    const double scale = (double(o.width_px) - left - right) / ww;
    const double map_h = wh * scale;
    const double height = std::ceil(map_h + top + bottom);
    if (height > 40000) throw std::invalid_argument("trace: the world is too tall for this width");
    const Frame f{w.at("origin").at(0).get<double>(), w.at("origin").at(1).get<double>(), scale, left, top, map_h};
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
        ext == "png" ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, o.width_px, int(height))
                     : cairo_svg_surface_create(out_path.c_str(), o.width_px, height),
        &cairo_surface_destroy);
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error(out_path + ": cannot create the picture (" +
                               cairo_status_to_string(cairo_surface_status(surface.get())) + ")");
    }
    std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), &cairo_destroy);
    draw(cr.get(), t, o, double(o.width_px), height, f);
    cairo_surface_flush(surface.get());
    cairo_status_t status = CAIRO_STATUS_SUCCESS;
    if (ext == "png") {
      status = cairo_surface_write_to_png(surface.get(), out_path.c_str());
    } else {
      cairo_surface_finish(surface.get());
      status = cairo_surface_status(surface.get());
    }
    if (status != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error(out_path + ": cannot write the picture (" + cairo_status_to_string(status) + ")");
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a gridnav trace: ") + e.what());
  }
}

}  // namespace gridnav::report
