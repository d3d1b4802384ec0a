// gridnav params: the DWA and navigator parameters, each with its unit, valid range, preset values and
// meaning, printed from the tables the YAML reader, validate() and the Python module use.
#include <fmt/core.h>

#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/control/dwa.hpp"
#include "gridnav/sim/navigator.hpp"

namespace gridnav::app {
namespace {

struct Row {
  std::string key, unit, valid, classic, improved, paper, help;
};

template <class P>
Row row_of(const Param<P>& f, const std::string& prefix) {
  Row r{prefix + f.name, f.unit, "", "", "", "", f.help};
  if (f.kind == ParamKind::Number || f.kind == ParamKind::Integer) {
    r.valid = f.range_text(false);  // the unit has its column
  } else {
    r.valid = f.kind == ParamKind::Flag ? "true or false" : f.choices;
  }
  return r;
}

template <class P, class Get>
void add_rows(std::vector<Row>& rows, const std::vector<Param<P>>& table, const std::string& prefix,
              Get get) {
  const control::DwaParams presets[3] = {control::DwaParams::classic(), control::DwaParams::improved(),
                                         control::DwaParams::paper()};
  for (const Param<P>& f : table) {
    Row r = row_of(f, prefix);
    r.classic = f.value_text(get(presets[0]));
    r.improved = f.value_text(get(presets[1]));
    r.paper = f.value_text(get(presets[2]));
    rows.push_back(std::move(r));
  }
}

std::vector<Row> navigator_rows() {
  std::vector<Row> rows;
  const sim::NavigatorParams defaults;
  for (const auto& f : sim::navigator_param_table()) {
    Row r = row_of(f, "");
    r.classic = f.value_text(defaults);
    rows.push_back(std::move(r));
  }
  for (const auto& f : sim::tracker_param_table()) {  // navigator: {tracker: {...}}
    Row r = row_of(f, "tracker.");
    r.classic = f.value_text(defaults.tracker);
    rows.push_back(std::move(r));
  }
  return rows;
}

int run_params(bool markdown) {
  std::vector<Row> rows;
  add_rows(rows, control::robot_param_table(), "robot.",
           [](const control::DwaParams& d) -> const control::RobotParams& { return d.robot; });
  // The one robot parameter that is a list, not a table row (its own reader, Footprint::polygon).
  rows.push_back({"robot.footprint", "m", "[] or 3-256 [x, y] points", "[]", "[]", "[]",
                  "nav2's polygon about the robot's centre (x forward); [] is the disc of robot.radius"});
  add_rows(rows, control::dwa_param_table(), "",
           [](const control::DwaParams& d) -> const control::DwaParams& { return d; });
  if (markdown) {
    fmt::print("| key | unit | valid | classic | improved | paper | what it does |\n");
    fmt::print("|---|---|---|---|---|---|---|\n");
    for (const Row& r : rows) {
      fmt::print("| `{}` | {} | {} | {} | {} | {} | {} |\n", r.key, r.unit, r.valid, r.classic, r.improved,
                 r.paper, r.help);
    }
    fmt::print("\n| `navigator:` key | unit | valid | default | what it does |\n|---|---|---|---|---|\n");
    for (const Row& r : navigator_rows()) {
      fmt::print("| `{}` | {} | {} | {} | {} |\n", r.key, r.unit, r.valid, r.classic, r.help);
    }
    return kExitOk;
  }
  for (const Row& r : navigator_rows()) {
    fmt::print("navigator.{:<26} {:<8} {:<24} default {:<6} {}\n", r.key, r.unit, r.valid, r.classic, r.help);
  }
  for (const Row& r : rows) {
    fmt::print("{:<26} {:<8} {:<24} classic {:<6} improved {:<6} paper {:<6} {}\n", r.key, r.unit, r.valid,
               r.classic, r.improved, r.paper, r.help);
  }
  return kExitOk;
}

}  // namespace

void add_params_command(CLI::App& root, Action& run) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* sub = root.add_subcommand("params",
                                      "The DWA and navigator parameters (YAML keys of dwa:, --dwa-set and "
                                      "navigator:): unit, range, defaults, meaning");
  sub->add_flag("--markdown", *markdown, "As a Markdown table (the README's)");
  sub->callback([markdown, &run] { run = [markdown] { return run_params(*markdown); }; });
}

}  // namespace gridnav::app
