#include "yaml_nodes.hpp"

#include "gridnav/io/error.hpp"
#include "text.hpp"

namespace gridnav::io::detail {

int64_t line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

YAML::Node load_yaml(std::string_view text, const std::string& file) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw ParseError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "invalid YAML: " + e.msg);
  }
}

double yaml_number(const YAML::Node& n, const std::string& key, const std::string& file) {
  double v = 0.0;
  if (!n.IsScalar() || !parse_double(n.Scalar(), v)) {
    throw ParseError(file, line_of(n), "'" + key + "' must be a finite number");
  }
  return v;
}

bool yaml_bool(const YAML::Node& n, const std::string& key, const std::string& file) {
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true" || s == "True" || s == "1") return true;
  if (s == "false" || s == "False" || s == "0") return false;
  throw ParseError(file, line_of(n), "'" + key + "' must be true or false");
}

}  // namespace gridnav::io::detail
