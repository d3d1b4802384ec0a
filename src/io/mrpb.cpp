#include "gridnav/io/mrpb.hpp"

#include <map>
#include <regex>

#include "gridnav/io/error.hpp"
#include "text.hpp"

namespace gridnav::io {

std::vector<MrpbCase> read_mrpb_config(const std::string& path) {
  const std::string text = detail::read_file(path, 1 << 20);
  const std::regex arg(R"re(<arg\s+name="(initial_pose_[xya]|goal_pose_[xya])"\s+default="([^"]+)"\s*/>)re");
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
    const std::string s(l);
    if (s.rfind("# Test", 0) == 0) flush();
    std::smatch m;
    if (std::regex_search(s, m, arg)) {
      double d = 0.0;
      if (!detail::parse_double(m[2].str(), d)) {
        throw ParseError(path, line, "'" + m[1].str() + "' must be a number");
      }
      v[m[1].str()] = d;
    }
  }
  flush();
  return out;
}

}  // namespace gridnav::io
