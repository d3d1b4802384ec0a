#include "gridnav/experiments/robots.hpp"

#include <map>
#include <stdexcept>

#include "gridnav/config/scenario.hpp"

namespace gridnav::experiments {
namespace {

const std::map<std::string, std::string>& presets() {
  static const std::map<std::string, std::string> all{
#include "robot_presets.inc"
  };
  return all;
}

sim::NavigatorParams preset_with_bases(const std::string& name, bool improved, int depth) {
  const std::string& text = robot_preset_text(name);
  const std::string file = "experiments/robots/" + name + ".yaml";
  const std::string base = config::robot_preset_base(text, file);
  if (depth > 8) throw std::invalid_argument(file + ": its bases go round in a circle");
  sim::NavigatorParams p;
  if (base.empty()) {
    p.dwa = improved ? control::DwaParams::improved() : control::DwaParams::classic();
  } else {
    p = preset_with_bases(base, improved, depth + 1);
  }
  return config::apply_robot_preset(p, text, file, improved);
}

}  // namespace

std::vector<std::string> robot_preset_names() {
  std::vector<std::string> out;
  for (const auto& [name, text] : presets()) out.push_back(name);
  return out;
}

const std::string& robot_preset_text(const std::string& name) {
  const auto it = presets().find(name);
  if (it != presets().end()) return it->second;
  std::string list;
  for (const auto& [n, text] : presets()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("no robot preset '" + name + "' (there are " + list + ")");
}

sim::NavigatorParams robot_preset(const std::string& name, bool improved) {
  return preset_with_bases(name, improved, 0);
}

}  // namespace gridnav::experiments
