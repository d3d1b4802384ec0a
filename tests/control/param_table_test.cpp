#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "gridnav/control/dwa.hpp"
#include "gridnav/sim/navigator.hpp"

namespace gridnav::control {
namespace {

// The number of fields of an aggregate: the most initializers it takes (each converts to any
// field's type, so a nested struct takes one, and brace elision never applies).
struct Any {
  template <class U>
  operator U() const;
};
template <class T, class... A>
constexpr size_t field_count(A... a) {
  if constexpr (requires { T{a..., Any{}}; }) {
    return field_count<T>(a..., Any{});
  } else {
    return sizeof...(A);
  }
}

TEST(ParamTable, EveryFieldHasItsRow) {
  // A field added to the struct and not to its table fails here.
  EXPECT_EQ(field_count<RobotParams>(), robot_param_table().size() + 1);  // + footprint (a list: its own key)
  EXPECT_EQ(field_count<DwaParams>(), dwa_param_table().size() + 1);      // + robot
  // + planner, planner_options, dwa and tracker, - track_lifetime (tracker.lifetime),
  // track_forecast_time (tracker.forecast_time) and cost_multiplier
  // (planner_options.cost.travel_multiplier)
  EXPECT_EQ(field_count<sim::NavigatorParams>(), sim::navigator_param_table().size() + 4 - 3);
  EXPECT_EQ(field_count<sim::TrackerParams>(), sim::tracker_param_table().size());
}

// Each row reaches its own field: changing one row's field changes no other row's value.
template <class P>
void rows_are_distinct(const std::vector<Param<P>>& table) {
  std::set<std::string> names;
  for (const Param<P>& f : table) {
    EXPECT_TRUE(names.insert(f.name).second) << "two rows named " << f.name;
    P p{};
    std::vector<std::string> before;
    for (const Param<P>& g : table) before.push_back(g.value_text(p));
    switch (f.kind) {
      case ParamKind::Number:
        f.number(p) = 12345.5;
        break;
      case ParamKind::Flag:
        f.flag(p) = !f.flag(p);
        break;
      case ParamKind::Integer:
        f.integer(p) = 777;
        break;
      case ParamKind::Choice: {
        // Another of the row's choices ("a, b or c").
        std::string list = f.choices, other;
        for (const char* sep : {", ", " or "}) {
          for (size_t at; (at = list.find(sep)) != std::string::npos;)
            list.replace(at, std::strlen(sep), "|");
        }
        for (size_t start = 0; start <= list.size() && other.empty();) {
          const size_t end = std::min(list.find('|', start), list.size());
          const std::string c = list.substr(start, end - start);
          if (c != f.get_choice(p)) other = c;
          start = end + 1;
        }
        ASSERT_FALSE(other.empty()) << f.name;
        f.set_choice(p, other);
        break;
      }
    }
    for (size_t k = 0; k < table.size(); ++k) {
      const bool self = std::string(table[k].name) == f.name;
      EXPECT_EQ(table[k].value_text(p) != before[k], self) << f.name << " touches " << table[k].name;
    }
  }
}

TEST(ParamTable, RowsReachDistinctFields) {
  rows_are_distinct(robot_param_table());
  rows_are_distinct(dwa_param_table());
  rows_are_distinct(sim::navigator_param_table());
}

TEST(ParamTable, RangesAreValidatesAndThePresetsPass) {
  for (const DwaParams& p : {DwaParams::classic(), DwaParams::improved(), DwaParams::paper()}) {
    EXPECT_NO_THROW(p.validate());
  }
  DwaParams p;
  p.robot.accel = -1.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("DWA parameter 'robot.accel' must be > 0 [m/s^2], got -1", 0), 0u)
        << e.what();
  }
  p = DwaParams();
  p.dt = std::nan("");
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = DwaParams();
  p.stand_time = 101.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'stand_time' must be in [0, 100] [s]"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gridnav::control
