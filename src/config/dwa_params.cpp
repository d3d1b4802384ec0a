#include "gridnav/config/dwa_params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

#include "dwa_node.hpp"
#include "io_shared.hpp"
#include "param_yaml.hpp"

namespace gridnav::config {

namespace {

using detail::line_of;

using Setter = std::function<void(control::DwaParams&, const YAML::Node&, const std::string&)>;

// The YAML reader of one table row (ranges are validate()'s, after every key is read: a
// range may depend on another key).
template <class P, class Get>
Setter setter(const Param<P>& f, const std::string& key, Get get) {
  return [f, key, get](control::DwaParams& d, const YAML::Node& n, const std::string& file) {
    Param<P> unbounded = f;
    if (f.kind == ParamKind::Number) unbounded.lo = -INFINITY, unbounded.hi = INFINITY;
    detail::read_param(unbounded, get(d), n, key, file);
  };
}

// Every key a DWA mapping may hold ("robot.<field>" for the robot's), from the tables.
std::map<std::string, Setter> fields() {
  std::map<std::string, Setter> f;
  for (const auto& r : control::robot_param_table()) {
    const std::string key = std::string("robot.") + r.name;
    f[key] = setter(r, key, [](control::DwaParams& d) -> control::RobotParams& { return d.robot; });
  }
  for (const auto& r : control::dwa_param_table()) {
    f[r.name] = setter(r, r.name, [](control::DwaParams& d) -> control::DwaParams& { return d; });
  }
  f["robot.footprint"] = [](control::DwaParams& d, const YAML::Node& n, const std::string& file) {
    d.robot.footprint = detail::read_footprint(n, "robot.footprint", file);
  };
  return f;
}

}  // namespace

std::vector<Point2D> detail::read_footprint(const YAML::Node& n, const std::string& key,
                                            const std::string& file) {
  // nav2 writes the footprint as a string, "[[x, y], ...]"; a YAML list of pairs is read too.
  const auto fail = [&](const std::string& what) {
    throw ParseError(file, line_of(n), "'" + key + "' " + what);
  };
  YAML::Node list = n;
  if (n.IsScalar()) {
    try {
      list.reset(YAML::Load(n.Scalar()));  // reset: = would overwrite the node n refers to
    } catch (const YAML::Exception&) {
      fail("must be a list of [x, y] points in metres (the string is not one)");
    }
  }
  if (!list.IsSequence())
    fail("must be a list of [x, y] points in metres, e.g. [[0.25, 0.2], [-0.25, 0.2], ...]");
  if (list.size() > Footprint::kMaxVertices)
    fail("has more than " + std::to_string(Footprint::kMaxVertices) + " points");
  std::vector<Point2D> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node q = list[i];
    if (!q.IsSequence() || q.size() != 2) fail("point " + std::to_string(i) + " must be a pair [x, y]");
    out.push_back({yaml_number(q[0], key, file), yaml_number(q[1], key, file)});
  }
  try {
    (void)Footprint::polygon(out);
  } catch (const std::invalid_argument& e) {
    fail(std::string("is not a usable polygon: ") + e.what());
  }
  return out;
}

control::DwaParams dwa_preset(std::string_view preset) {
  if (preset == "classic" || preset == "default") return control::DwaParams::classic();
  if (preset == "improved") return control::DwaParams::improved();
  if (preset == "paper") return control::DwaParams::paper();
  throw std::invalid_argument("unknown DWA preset '" + std::string(preset) +
                              "' (known: classic, improved, paper)");
}

control::DwaParams parse_dwa_params(std::string_view yaml, const std::string& name) {
  return detail::parse_dwa_node(detail::load_yaml(yaml, name), name);
}

control::DwaParams detail::parse_dwa_node(const YAML::Node& root, const std::string& name) {
  return apply_dwa_node(control::DwaParams::classic(), root, name);
}

control::DwaParams override_dwa_params(const control::DwaParams& base, std::string_view yaml,
                                       const std::string& name) {
  return detail::apply_dwa_node(base, detail::load_yaml(yaml, name), name);
}

control::DwaParams detail::apply_dwa_node(control::DwaParams p, const YAML::Node& root,
                                          const std::string& name) {
  if (root.IsNull()) return p;
  if (!root.IsMap()) throw ParseError(name, 0, "expected a YAML mapping of DWA parameters");
  if (const YAML::Node preset = root["preset"]) {
    try {
      p = dwa_preset(preset.IsScalar() ? preset.Scalar() : "");
    } catch (const std::invalid_argument& e) {
      throw ParseError(name, line_of(preset), e.what());
    }
  }
  const auto known = fields();
  std::map<std::string, int64_t> lines;
  auto apply = [&](const std::string& key, const YAML::Node& value) {
    const auto it = known.find(key);
    if (it == known.end()) {
      throw ParseError(name, line_of(value), "unknown key '" + key + "'");
    }
    it->second(p, value, name);
    lines[key] = line_of(value);
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key == "preset") continue;
    if (key == "robot") {
      if (!kv.second.IsMap()) throw ParseError(name, line_of(kv.second), "'robot' must be a mapping");
      for (const auto& r : kv.second) apply("robot." + r.first.Scalar(), r.second);
      continue;
    }
    apply(key, kv.second);
  }
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    // The message names the key: point at its line when the file set it (else at the
    // parameters' own line: a rule between several keys).
    const std::string what = e.what();
    const size_t a = what.find('\''), b = what.find('\'', a + 1);
    const std::string key =
        a != std::string::npos && b != std::string::npos ? what.substr(a + 1, b - a - 1) : "";
    const auto it = lines.find(key);
    throw ParseError(name, it != lines.end() ? it->second : line_of(root), what);
  }
  return p;
}

control::DwaParams read_dwa_params(const std::string& path) {
  return parse_dwa_params(detail::read_file(path, 1 << 20), path);
}

}  // namespace gridnav::config
