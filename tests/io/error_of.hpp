#pragma once
#include <string>

#include "gridnav/io/error.hpp"

namespace gridnav::io {

/// The what() of the ParseError that `f` throws, or "" when it throws none.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace gridnav::io
