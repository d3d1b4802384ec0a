#pragma once
// The BARN benchmark (Perille et al. 2020) as this repository's data holds it: the 300
// occupancy fields in one .npy stack and their metadata.json (one object per world).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gridnav/core/grid.hpp"

namespace gridnav::io {

/// One world's metadata: its planned path's end cells, as (row, column) of the field (row 0
/// at the top, as the data writes them), and that path's length.
struct BarnMeta {
  int32_t start_row = 0, start_col = 0;
  int32_t goal_row = 0, goal_col = 0;
  double path_len_m = 0.0;  // > 0
};

struct BarnData {
  std::vector<Grid> fields;    // kBarnSide x kBarnSide each, y up (row 0 of the data is y = 29)
  std::vector<BarnMeta> meta;  // one per field
};

inline constexpr int32_t kBarnSide = 30;  // cells of 0.15 m

/// Reads the fields and their metadata. Every field must be kBarnSide x kBarnSide, the
/// metadata a JSON list with one object per field whose path_start_rc and path_goal_rc are
/// [row, column] inside the field and whose path_len_m is a number > 0. Errors are ParseError
/// naming the file, the world and the key ("metadata.json: world 3: 'path_len_m' must be a
/// number > 0").
BarnData read_barn(const std::string& npy_path, const std::string& metadata_path);
/// The metadata alone from its text (a list of `fields` objects); `path` names it in errors.
std::vector<BarnMeta> parse_barn_metadata(std::string_view text, const std::string& path, size_t fields);

}  // namespace gridnav::io
