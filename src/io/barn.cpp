#include "gridnav/io/barn.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "gridnav/io/error.hpp"
#include "gridnav/io/npy.hpp"
#include "text.hpp"

namespace gridnav::io {
namespace {

using nlohmann::json;

// A JSON syntax error at its line (nlohmann reports the byte).
json parse_json(std::string_view text, const std::string& file) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    const size_t at = std::min(text.size(), size_t(e.byte));
    const int64_t line = 1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n');
    throw ParseError(file, line, std::string("invalid JSON: ") + e.what());
  } catch (const json::exception& e) {  // a number out of range (1e999) is not a parse_error
    throw ParseError(file, 0, std::string("invalid JSON: ") + e.what());
  }
}

// [row, column] inside the field.
void read_cell(const json& w, const char* key, const std::string& where, int32_t& row, int32_t& col) {
  const auto it = w.find(key);
  auto in_field = [](const json& v) {
    return v.is_number_integer() && v.get<int64_t>() >= 0 && v.get<int64_t>() < kBarnSide;
  };
  if (it == w.end() || !it->is_array() || it->size() != 2 || !in_field((*it)[0]) || !in_field((*it)[1])) {
    throw std::invalid_argument(where + "'" + key + "' must be [row, column], integers in 0.." +
                                std::to_string(kBarnSide - 1));
  }
  row = (*it)[0].get<int32_t>();
  col = (*it)[1].get<int32_t>();
}

BarnMeta read_world(const json& w, size_t i) {
  const std::string where = "world " + std::to_string(i) + ": ";
  if (!w.is_object()) throw std::invalid_argument(where + "expected an object");
  BarnMeta m;
  read_cell(w, "path_start_rc", where, m.start_row, m.start_col);
  read_cell(w, "path_goal_rc", where, m.goal_row, m.goal_col);
  const auto len = w.find("path_len_m");
  if (len == w.end() || !len->is_number() || !(len->get<double>() > 0.0) ||
      !std::isfinite(len->get<double>())) {
    throw std::invalid_argument(where + "'path_len_m' must be a number > 0");
  }
  m.path_len_m = len->get<double>();
  return m;
}

}  // namespace

BarnData read_barn(const std::string& npy_path, const std::string& metadata_path) {
  BarnData out;
  out.fields = read_npy_grids(npy_path);
  for (size_t i = 0; i < out.fields.size(); ++i) {
    const Grid& g = out.fields[i];
    if (g.width() != kBarnSide || g.height() != kBarnSide) {
      throw ParseError(npy_path, 0,
                       "field " + std::to_string(i) + " is " + std::to_string(g.width()) + " x " +
                           std::to_string(g.height()) + "; BARN's are " + std::to_string(kBarnSide) + " x " +
                           std::to_string(kBarnSide));
    }
  }
  out.meta = parse_barn_metadata(detail::read_file(metadata_path, uint64_t(1) << 26), metadata_path,
                                 out.fields.size());
  return out;
}

std::vector<BarnMeta> parse_barn_metadata(std::string_view text, const std::string& path, size_t fields) {
  const json meta = parse_json(text, path);
  if (!meta.is_array() || meta.size() != fields) {
    throw ParseError(path, 0, "expected a list of " + std::to_string(fields) + " objects, one per field");
  }
  std::vector<BarnMeta> out;
  for (size_t i = 0; i < meta.size(); ++i) {
    try {
      out.push_back(read_world(meta[i], i));
    } catch (const std::invalid_argument& e) {
      throw ParseError(path, 0, e.what());
    }
  }
  return out;
}

}  // namespace gridnav::io
