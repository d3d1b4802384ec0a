// The simple subgoal graph's parts: the subgoals are the obstacles' convex corners, and the scan
// reaches the subgoals of the octile move patterns that pass no other subgoal.
#include "subgoal_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "../support/test_maps.hpp"

namespace gridnav::plan::detail {
namespace {

std::vector<Cell> reached(const SubgoalGraph& graph, Cell from) {
  std::vector<uint32_t> ids;
  graph.reachable(from, ids);
  std::vector<Cell> cells;
  for (const uint32_t i : ids) cells.push_back(graph.cell(i));
  std::sort(cells.begin(), cells.end(), [](Cell a, Cell b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return cells;
}

TEST(SubgoalGraph, TheSubgoalsAreTheObstaclesConvexCorners) {
  // One 2 x 2 block: its four diagonal neighbours are the subgoals; the map's edge makes none.
  const Grid g = test::grid_from_rows({
      "......",
      "......",
      "..##..",
      "..##..",
      "......",
      "......",
  });
  const SubgoalGraph graph(g);
  ASSERT_EQ(graph.size(), 4u);
  for (const Cell c : {Cell{1, 1}, Cell{4, 1}, Cell{1, 4}, Cell{4, 4}})
    EXPECT_NE(graph.id(c), SubgoalGraph::kNone);
  EXPECT_EQ(graph.id({0, 0}), SubgoalGraph::kNone);
  EXPECT_EQ(graph.id({2, 1}), SubgoalGraph::kNone);  // beside the block, not at its corner
  // Each corner reaches the two beside it in a straight line; the one across the block is
  // reached only round it, through one of them.
  EXPECT_EQ(reached(graph, {1, 1}), (std::vector<Cell>{{4, 1}, {1, 4}}));
  // A free cell off the graph: the corner (0, 5) reaches (1, 4) diagonally; the others lie on
  // patterns through it.
  EXPECT_EQ(reached(graph, {0, 5}), (std::vector<Cell>{{1, 4}}));
  // (3, 0) below the block: (4, 1) diagonally, (1, 1) one diagonal step and then straight.
  EXPECT_EQ(reached(graph, {3, 0}), (std::vector<Cell>{{1, 1}, {4, 1}}));
}

TEST(SubgoalGraph, ScansStopAtTheFirstSubgoal) {
  // Two blocks in a row: from the left end of the corridor above them, the straight scan stops
  // at the first block's corner, not the second's.
  const Grid g = test::grid_from_rows({
      "..........",
      ".##...##..",
      "..........",
  });
  const SubgoalGraph graph(g);
  const std::vector<Cell> from_left = reached(graph, {0, 0});
  EXPECT_TRUE(std::find(from_left.begin(), from_left.end(), Cell{3, 0}) != from_left.end());
  EXPECT_TRUE(std::find(from_left.begin(), from_left.end(), Cell{5, 0}) == from_left.end());
  EXPECT_TRUE(std::find(from_left.begin(), from_left.end(), Cell{8, 0}) == from_left.end());
  EXPECT_GT(graph.edges(), 0u);
  EXPECT_GT(graph.bytes(), size_t(12 * g.cell_count() - 1));  // 4 bytes of id, 8 of clearance a cell
}

TEST(SubgoalGraph, CorridorBendsAreChainsTheSearchCrosses) {
  // A corridor that bends round two walls: its bends have two neighbours each, so they lie on
  // one chain between the corridor's ends, and the ends are joined by one arc of its length.
  const Grid g = test::grid_from_rows({
      ".....#....",
      "####.#.##.",
      "...#.#.#..",
      "...#...#..",
      "...#####..",
      "..........",
  });
  const SubgoalGraph graph(g);
  int32_t on_chains = 0;
  for (uint32_t id = 0; id < graph.size(); ++id) on_chains += graph.chain_of(id) != SubgoalGraph::kNone;
  ASSERT_GT(on_chains, 0);
  for (uint32_t id = 0; id < graph.size(); ++id) {
    const int32_t c = graph.chain_of(id);
    if (c == SubgoalGraph::kNone) continue;
    const SubgoalGraph::Chain& ch = graph.chain(c);
    EXPECT_EQ(graph.chain_of(ch.p), SubgoalGraph::kNone);  // its ends are not on chains
    EXPECT_EQ(graph.chain_of(ch.q), SubgoalGraph::kNone);
    EXPECT_EQ(ch.nodes[size_t(graph.place_on_chain(id))], id);
    EXPECT_GT(ch.length, ch.from_p.back());
    // The ends have an arc over the chain, of its length.
    bool arc = false;
    for (uint32_t k = graph.first(ch.p); k < graph.first(ch.p + 1); ++k) {
      arc = arc || (graph.arc(k).chain == c && graph.arc(k).to == ch.q && graph.arc(k).cost == ch.length);
    }
    EXPECT_TRUE(arc);
  }
}

}  // namespace
}  // namespace gridnav::plan::detail
