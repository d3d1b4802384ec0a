#pragma once
// NumPy .npy occupancy arrays (as the BARN dataset ships them): any nonzero value is blocked, or
// with a threshold every value at or above it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gridnav/io/map.hpp"

namespace gridnav::io {

/// Parses a .npy file's bytes holding a 2-D (H, W) array, or a 3-D (N, H, W) stack, of bool,
/// signed or unsigned integers of 1, 2, 4 or 8 bytes, or floats of 4 or 8, either byte order, C or
/// Fortran order. A cell is blocked when its value is nonzero, or with `threshold` when it is at
/// least that (a float array needs one; a NaN in it is refused). Row 0 of each array becomes
/// y = H - 1. Throws ParseError for anything else.
std::vector<Grid> parse_npy_grids(std::string_view bytes, const std::string& name,
                                  std::optional<double> threshold = std::nullopt);
/// A single 2-D array as a map.
MapData read_npy_map(const std::string& path, std::optional<double> threshold = std::nullopt);
/// Every grid of a 2-D or 3-D file.
std::vector<Grid> read_npy_grids(const std::string& path, std::optional<double> threshold = std::nullopt);

}  // namespace gridnav::io
