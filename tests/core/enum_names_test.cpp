#include "gridnav/core/enum_names.hpp"

#include <gtest/gtest.h>

#include <string>

#include "gridnav/control/dwa.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav {
namespace {

template <class E, size_t N, class Parse>
void round_trips(const EnumNames<E, N>& names, Parse parse) {
  for (const auto& [value, name] : names) {
    EXPECT_EQ(parse(name, ""), value) << name;
    EXPECT_STREQ(to_string(value), name);
  }
}

TEST(EnumNames, EveryNameRoundTrips) {
  using control::to_string;
  using plan::to_string;
  using sim::to_string;
  round_trips(plan::kWeightFormNames, plan::parse_weight_form);
  round_trips(plan::kBaseHeuristicNames, plan::parse_base_heuristic);
  round_trips(control::kNormalizationNames, control::parse_normalization);
  round_trips(sim::kCellShapeNames, sim::parse_cell_shape);
}

TEST(EnumNames, AnUnknownNameListsTheChoices) {
  try {
    plan::parse_weight_form("cosine");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "must be one-plus-sine, sine, linear or none, got 'cosine'");
  }
  try {
    sim::parse_cell_shape(std::string("sq\nuare", 7) + std::string(100, 'x'));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    // Shortened, and a control character shown as '?'.
    EXPECT_EQ(std::string(e.what()), "must be square or disc, got 'sq?uare" + std::string(33, 'x') + "'");
  }
  try {
    plan::parse_base_heuristic("manhattan", "--heuristic");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--heuristic must be euclidean or octile, got 'manhattan'");
  }
  EXPECT_THROW(control::parse_normalization(""), std::invalid_argument);
  EXPECT_THROW(plan::parse_base_heuristic("Euclidean"), std::invalid_argument);  // names are exact
}

}  // namespace
}  // namespace gridnav
