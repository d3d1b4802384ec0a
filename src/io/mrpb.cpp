#include "gridnav/io/mrpb.hpp"

#include <map>
#include <string_view>

#include "gridnav/io/error.hpp"
#include "text.hpp"

namespace gridnav::io {
namespace {

// The value of attribute `key` in a tag's text (`key="value"`), or false. A scan, not a regex:
// std::regex recurses once per character and overflowed the stack on a 50 KB line.
bool attribute(std::string_view tag, std::string_view key, std::string_view& value) {
  for (size_t at = tag.find(key); at != std::string_view::npos; at = tag.find(key, at + 1)) {
    const bool starts = at == 0 || tag[at - 1] == ' ' || tag[at - 1] == '\t';
    size_t i = at + key.size();
    while (i < tag.size() && (tag[i] == ' ' || tag[i] == '\t')) ++i;
    if (!starts || i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && (tag[i] == ' ' || tag[i] == '\t')) ++i;
    if (i >= tag.size() || tag[i] != '"') continue;
    const size_t end = tag.find('"', i + 1);
    if (end == std::string_view::npos) return false;
    value = tag.substr(i + 1, end - i - 1);
    return true;
  }
  return false;
}

// <arg name="initial_pose_x" default="3.395"/>: the pose keys only.
bool pose_arg(std::string_view line, std::string_view& name, std::string_view& value) {
  const size_t open = line.find("<arg");
  if (open == std::string_view::npos) return false;
  const size_t close = line.find("/>", open);
  const std::string_view tag =
      line.substr(open + 4, close == std::string_view::npos ? line.npos : close - open - 4);
  if (!attribute(tag, "name", name) || !attribute(tag, "default", value) || value.empty()) return false;
  for (const char* k :
       {"initial_pose_x", "initial_pose_y", "initial_pose_a", "goal_pose_x", "goal_pose_y", "goal_pose_a"}) {
    if (name == k) return true;
  }
  return false;
}

}  // namespace

std::vector<MrpbCase> read_mrpb_config(const std::string& path) {
  return parse_mrpb_config(detail::read_file(path, 1 << 20), path);
}

std::vector<MrpbCase> parse_mrpb_config(std::string_view text, const std::string& path) {
  std::vector<MrpbCase> out;
  std::map<std::string, double> v;
  int64_t line = 0;
  detail::Lines lines(text);
  std::string_view l;
  auto flush = [&] {
    if (v.empty()) return;
    for (const char* k :
         {"initial_pose_x", "initial_pose_y", "initial_pose_a", "goal_pose_x", "goal_pose_y"}) {
      if (!v.count(k)) throw ParseError(path, line, std::string("test case without ") + k);
    }
    out.push_back({{v["initial_pose_x"], v["initial_pose_y"], v["initial_pose_a"]},
                   {v["goal_pose_x"], v["goal_pose_y"]}});
    v.clear();
  };
  while (lines.next(l)) {
    line = lines.number();
    if (l.rfind("# Test", 0) == 0) flush();
    std::string_view name, value;
    if (pose_arg(l, name, value)) {
      double d = 0.0;
      if (!detail::parse_double(value, d))
        throw ParseError(path, line, "'" + std::string(name) + "' must be a number");
      v[std::string(name)] = d;
    }
  }
  flush();
  // A config without a case would make a suite of none, reported as run.
  if (out.empty()) {
    throw ParseError(path, 0,
                     "no test case: expected the lines <arg name=\"initial_pose_x\" default=\"...\"/> (and "
                     "initial_pose_y, initial_pose_a, goal_pose_x, goal_pose_y)");
  }
  return out;
}

}  // namespace gridnav::io
