// gridnav render: a trace as a picture.
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/io/file.hpp"
#include "gridnav/report/render.hpp"
#include "gridnav/report/replay.hpp"

namespace gridnav::app {
namespace {

struct RenderArgs {
  std::string trace;
  std::string out;
  int width = 900;
  std::string title;
  bool velocity = false;
  bool crop = false;
};

int run_render(const RenderArgs& a) {
  const std::string text = io::read_text_file(a.trace, uint64_t(1) << 30);
  report::RenderOptions o;
  o.width_px = a.width;
  o.title = a.title;
  o.crop = a.crop;
  try {
    if (a.out.ends_with(".html")) {
      report::write_replay(text, a.out);
    } else if (a.velocity) {
      report::render_velocity(text, a.out, o);
    } else {
      report::render_trace(text, a.out, o);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(a.trace + ": " + e.what());
  }
  return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& root, Action& run) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = root.add_subcommand(
      "render", "Draw a trace (gridnav simulate --trace) as PNG or SVG, or write its replay page (.html)");
  sub->add_option("trace", args->trace, "Trace JSON file")->required();
  sub->add_option("-o,--out", args->out,
                  "File to write: FILE.png or FILE.svg, or FILE.html (the replay page)")
      ->required();
  sub->add_flag("--velocity", args->velocity,
                "Draw v and omega over time with the mover encounters shaded (the paper's Figure 10)");
  sub->add_option("--width", args->width, "Picture width [px] (the height follows the map)")
      ->capture_default_str();
  sub->add_option("--title", args->title, "Title (default: the scenario's name)");
  sub->add_flag("--crop", args->crop,
                "Show only the occupied area: the free cells with the robot's poses, one cell of margin");
  sub->callback([args, &run] { run = [args] { return run_render(*args); }; });
}

}  // namespace gridnav::app
