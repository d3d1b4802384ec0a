#pragma once
// A parameter struct described once: each field's name, kind, unit, valid range and help. The
// YAML readers, validate(), the Python properties and the README's tables are made from it
// (OMPL's declareParam is the model), so a parameter cannot be known to one and not the others.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gridnav {

/// A number as messages and tables print it: "%g" (1e-300, not 0.000000; 0.3, not 0.300000).
inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

enum class ParamKind { Number, Flag, Integer, Choice };

template <class P>
struct Param {
  const char* name;  // the YAML key and the Python property
  ParamKind kind;
  const char* unit;  // "m", "m/s", ... ("" for none)
  const char* help;
  // Number and Integer: the valid range, each end closed or open; +-inf: unbounded.
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;
  double& (*number)(P&) = nullptr;
  bool& (*flag)(P&) = nullptr;
  int& (*integer)(P&) = nullptr;
  // Choice: the value's name, and setting it by name (throws std::invalid_argument listing the
  // names for an unknown one).
  const char* (*get_choice)(const P&) = nullptr;
  void (*set_choice)(P&, std::string_view) = nullptr;
  const char* choices = "";  // "none, sum or minmax"

  /// A number in [lo, hi] (an end open when *_open).
  static Param make_number(const char* name, const char* unit, const char* help, double lo, double hi,
                           bool lo_open, bool hi_open, double& (*ref)(P&)) {
    Param p{name, ParamKind::Number, unit, help};
    p.lo = lo;
    p.hi = hi;
    p.lo_open = lo_open;
    p.hi_open = hi_open;
    p.number = ref;
    return p;
  }
  static Param make_flag(const char* name, const char* help, bool& (*ref)(P&)) {
    Param p{name, ParamKind::Flag, "", help};
    p.flag = ref;
    return p;
  }
  static Param make_integer(const char* name, const char* help, int lo, int hi, int& (*ref)(P&)) {
    Param p{name, ParamKind::Integer, "", help};
    p.lo = lo;
    p.hi = hi;
    p.integer = ref;
    return p;
  }
  /// One of the names `choices` lists ("none, sum or minmax"), read and written by get and set.
  static Param make_choice(const char* name, const char* help, const char* choices,
                           const char* (*get)(const P&), void (*set)(P&, std::string_view)) {
    Param p{name, ParamKind::Choice, "", help};
    p.get_choice = get;
    p.set_choice = set;
    p.choices = choices;
    return p;
  }

  bool in_range(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    return hi_open ? v < hi : v <= hi;
  }
  /// What in_range demands, as an error message says it: "> 0 [m/s]", "in (0, 10] [s]",
  /// "an integer in 0..10000", "finite [m]" (without the unit when with_unit is false).
  std::string range_text(bool with_unit = true) const {
    const auto num = number_text;
    std::string out;
    if (kind == ParamKind::Integer) {
      out = "an integer in " + num(lo) + ".." + num(hi);
    } else if (std::isinf(lo) && std::isinf(hi)) {
      out = "finite";
    } else if (std::isinf(hi)) {
      out = (lo_open ? "> " : ">= ") + num(lo);
    } else if (std::isinf(lo)) {
      out = (hi_open ? "< " : "<= ") + num(hi);
    } else {
      out = std::string("in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
    }
    if (with_unit && *unit) out += std::string(" [") + unit + "]";
    return out;
  }
  /// The field's value as text (for tables and messages).
  std::string value_text(const P& p) const {
    P& q = const_cast<P&>(p);  // the accessors are shared by reading and writing
    switch (kind) {
      case ParamKind::Number:
        return number_text(number(q));
      case ParamKind::Flag:
        return flag(q) ? "true" : "false";
      case ParamKind::Integer:
        return std::to_string(integer(q));
      case ParamKind::Choice:
        return get_choice(p);
    }
    return "";
  }
};

/// Throws std::invalid_argument "<what> '<prefix><name>' must be <range>, got <value>" for the
/// first Number or Integer field of p out of its range (NaN included).
template <class P>
void check_ranges(const std::vector<Param<P>>& table, const P& p, const std::string& what,
                  const std::string& prefix = "") {
  P& q = const_cast<P&>(p);
  for (const Param<P>& f : table) {
    double v = 0.0;
    if (f.kind == ParamKind::Number) {
      v = f.number(q);
    } else if (f.kind == ParamKind::Integer) {
      v = f.integer(q);
    } else {
      continue;
    }
    if (!f.in_range(v)) {
      throw std::invalid_argument(what + " '" + prefix + f.name + "' must be " + f.range_text() + ", got " +
                                  number_text(v));
    }
  }
}

}  // namespace gridnav
