#pragma once
// [ours] A space-time search for the first seconds of the way to the goal: a time-expanded A*
// over a lattice of the planning grid's cells round the robot, where a state is a cell at a time
// and a move either waits or goes to one of the 8 neighbours, and every state is checked against
// the tracked movers where they are predicted at that time (their outline, the robot's radius, a
// margin that grows with the prediction's age). Past the horizon the movers are not known well
// enough to plan against: a state at the horizon ends the search, scored by its time plus the
// static cost to go (Dijkstra from the goal on the planning grid) at the planning speed. The
// result says where the robot can be at each time in the next seconds, out of every predicted
// sweep, and still make the most progress; the navigator aims at its point `lead` seconds ahead.
// (Safe-interval path planning, Phillips and Likhachev 2011, keeps intervals instead of time
// steps; over a 5 s horizon the time-expanded lattice is small, so the plain one is used.)
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <utility>
#include <vector>

#include "gridnav/control/moving_obstacle.hpp"
#include "gridnav/core/grid.hpp"
#include "gridnav/core/types.hpp"

namespace gridnav::sim {

struct SpaceTimeParams {
  double horizon = 5.0;        // [s] the movers are planned against this far ahead
  double speed = 0.9;          // [m/s] of a straight move (a diagonal one at 0.94 of it)
  double margin = 0.1;         // [m] kept from a mover's outline beyond the robot's radius
  double growth = 0.1;         // [m/s] the margin grows by this per second of prediction
  double spacing = 0.2;        // [m] the lattice's spacing, at least one cell (a whole number of them)
  double robot_radius = 0.25;  // [m]
  /// States taken from the queue before the search gives up (!ok): with every way closed it
  /// would look at all of the lattice's states (about 100,000 over 5 s, 10 ms) before saying so.
  size_t max_expanded = 20000;
  /// Throws std::invalid_argument naming a bad value.
  void validate() const;
};

/// Where the robot is to be: point k at time k * step [s] from now (the last at the horizon or
/// at the goal).
struct SpaceTimePath {
  bool ok = false;
  std::vector<Point2D> points;
  double step = 0.0;         // [s]
  double cost = 0.0;         // [s] the time at its end plus the cost to go from there
  size_t expanded = 0;       // states taken from the queue
  bool constrained = false;  // a mover closed a state the search looked at
  /// The point `t` seconds from now (the last point after the end).
  Point2D at(double t) const;
};

class SpaceTimePlanner {
 public:
  /// For grids of this origin and resolution. The (inflated) planning grid is handed to each
  /// call, not kept: its passable cells are free for the robot's centre.
  SpaceTimePlanner(Point2D origin, double resolution);
  /// The static cost to go [m] to `goal` on `planning` (octile Dijkstra from the goal's cell;
  /// reached within `tolerance` of the goal): computed here, once per goal and grid.
  void set_goal(const Grid& planning, Point2D goal, double tolerance);
  /// [m] the cost to go from cell c (+inf where the goal cannot be reached).
  double cost_to_go(Cell c) const;
  /// The best way from `start` (its cell need not be passable: the robot may sit in the
  /// inflation) among `movers` predicted from now, or !ok when every way meets one, on the grid
  /// set_goal was given (std::invalid_argument for one of another size).
  SpaceTimePath plan(const Grid& planning, Point2D start, const std::vector<control::MovingObstacle>& movers,
                     const SpaceTimeParams& p);

 private:
  struct Lattice;
  Cell cell_of(Point2D q) const;
  Point2D centre(Cell c) const;
  Lattice lattice(Point2D start, const std::vector<control::MovingObstacle>& movers,
                  const SpaceTimeParams& p) const;
  void prepare(size_t states);
  bool free_at(const Lattice& L, size_t s, const SpaceTimeParams& p, SpaceTimePath& out);
  bool passable_move(const Lattice& L, Cell c, int32_t dx, int32_t dy) const;
  void expand(const Lattice& L, size_t s, const SpaceTimeParams& p, SpaceTimePath& out);
  void trace_back(const Lattice& L, size_t end, Point2D start, SpaceTimePath& out) const;

  const Grid* grid_ = nullptr;      // the grid of the call under way
  int32_t width_ = 0, height_ = 0;  // of set_goal's grid
  Point2D origin_;
  double resolution_;
  std::vector<float> to_go_;  // per cell, [m]
  // The search's memory, kept between calls (the lattice's states: node * layers + k). Left
  // uninitialised but for the stamps (zeroed pages from the system, touched only where a search
  // goes): a state's g_, parent_ and verdict_ hold only where its stamp is this call's (making
  // and clearing 2.5 MB took 6 ms of a robot's first cycle).
  struct FreeDeleter {
    void operator()(void* q) const { std::free(q); }
  };
  template <class T>
  using Buffer = std::unique_ptr<T[], FreeDeleter>;
  size_t capacity_ = 0;
  Buffer<double> g_;
  Buffer<int64_t> parent_;
  Buffer<uint32_t> stamp_, verdict_stamp_;
  Buffer<uint8_t> verdict_;                      // 1: free of the movers
  std::vector<std::pair<double, size_t>> open_;  // a binary heap on f
  uint32_t generation_ = 0;
};

}  // namespace gridnav::sim
