#include "gridnav/report/trace.hpp"

#include <nlohmann/json.hpp>

namespace gridnav::report {
namespace {

nlohmann::json outcome(const sim::EpisodeResult& r) {
  nlohmann::json j;
  j["success"] = r.success;
  j["collision"] = r.collision;
  j["timeout"] = r.timeout;
  j["no_path"] = r.no_path;
  j["time_s"] = r.time_s;
  j["path_length"] = r.path_length;
  j["min_clearance"] = r.min_clearance;
  j["time_below_safe_s"] = r.time_below_safe;
  j["replans"] = r.replans;
  j["steps"] = r.steps;
  nlohmann::json contacts = nlohmann::json::array();
  for (const sim::Contact& c : r.contacts) {
    contacts.push_back(
        {{"t", c.t},
         {"obstacle", c.mover < 0 ? std::string("static") : "mover " + std::to_string(c.mover)},
         {"robot_speed", c.robot_speed},
         {"robot_moving_towards", c.robot_moving_towards}});
  }
  j["contacts"] = std::move(contacts);
  return j;
}

}  // namespace

std::string summary_json(const sim::EpisodeResult& r) {
  nlohmann::json j = outcome(r);
  j["mean_cycle_us"] = r.mean_cycle_us;
  j["p50_cycle_us"] = r.p50_cycle_us;
  j["p95_cycle_us"] = r.p95_cycle_us;
  j["p99_cycle_us"] = r.p99_cycle_us;
  j["max_cycle_us"] = r.max_cycle_us;
  return j.dump();
}

sim::EpisodeResult run_without_movers(const config::Scenario& s) {
  sim::World w = s.world;
  w.movers.clear();
  sim::EpisodeSpec spec = s.episode;
  spec.record_trace = true;
  spec.record_search = false;
  return sim::run_episode(w, spec, s.navigator);
}

namespace {

// The trace's world: the grid, the cells known and unknown at the start, the movers' tracks.
nlohmann::json world_json(const sim::World& w) {
  nlohmann::json world;
  world["width"] = w.truth.width();
  world["height"] = w.truth.height();
  world["resolution"] = w.resolution;
  world["origin"] = {w.origin.x, w.origin.y};
  world["cell_shape"] = sim::to_string(w.cell_shape);
  nlohmann::json known = nlohmann::json::array(), unknown = nlohmann::json::array();
  for (int32_t y = 0; y < w.truth.height(); ++y) {
    for (int32_t x = 0; x < w.truth.width(); ++x) {
      if (w.known.blocked(x, y)) {
        known.push_back({x, y});
      } else if (w.truth.blocked(x, y)) {
        unknown.push_back({x, y});
      }
    }
  }
  world["known_cells"] = std::move(known);
  world["unknown_cells"] = std::move(unknown);
  nlohmann::json movers = nlohmann::json::array();
  for (const sim::Mover& m : w.movers) {
    nlohmann::json mj;
    mj["shape"] = m.box ? "box" : "disc";
    mj["radius"] = m.radius;
    mj["half_extent"] = {m.half_extent.x, m.half_extent.y};
    mj["speed"] = m.speed;
    mj["loop"] = m.loop;
    mj["phase"] = m.phase;
    nlohmann::json wps = nlohmann::json::array();
    for (const Point2D& q : m.waypoints) wps.push_back({q.x, q.y});
    mj["waypoints"] = std::move(wps);
    movers.push_back(std::move(mj));
  }
  world["movers"] = std::move(movers);
  return world;
}

// One control cycle of the trace.
nlohmann::json step_json(const sim::TraceStep& t) {
  nlohmann::json e;
  e["t"] = t.t;
  e["x"] = t.pose.x;
  e["y"] = t.pose.y;
  e["yaw"] = t.pose.yaw;
  e["v"] = t.command.v;
  e["omega"] = t.command.omega;
  e["left"] = t.wheels.left;
  e["right"] = t.wheels.right;
  e["subgoal"] = {t.subgoal.x, t.subgoal.y};
  e["gap"] = t.gap;
  if (t.replanned) e["replan"] = t.replan_reason;
  if (!t.revealed.empty()) {
    nlohmann::json cells = nlohmann::json::array();
    for (const Cell& c : t.revealed) cells.push_back({c.x, c.y});
    e["revealed"] = std::move(cells);
  }
  nlohmann::json ms = nlohmann::json::array();
  for (const Point2D& m : t.movers) ms.push_back({m.x, m.y});
  e["movers"] = std::move(ms);
  if (!t.tracked.empty()) {
    nlohmann::json tr = nlohmann::json::array();
    for (const control::MovingObstacle& o : t.tracked)
      tr.push_back({o.position.x, o.position.y, o.velocity.x, o.velocity.y});
    e["tracked"] = std::move(tr);
  }
  if (t.evasive) e["evasive"] = true;
  if (t.holding) e["holding"] = true;
  if (!t.rollouts.empty()) {
    nlohmann::json rs = nlohmann::json::array();
    for (const sim::RolloutRecord& q : t.rollouts) {
      rs.push_back({q.command.v, q.command.omega, int(q.admissible), int(q.chosen)});
    }
    e["rollouts"] = std::move(rs);
  }
  return e;
}

// One plan of the trace: when, why, its jump points, the smoothed reference, the search.
nlohmann::json plan_json(const sim::PlanRecord& p) {
  nlohmann::json e;
  e["t"] = p.t;
  e["reason"] = p.reason;
  e["found"] = p.found;
  nlohmann::json jp = nlohmann::json::array(), ref = nlohmann::json::array();
  for (const Cell& c : p.jump_points) jp.push_back({c.x, c.y});
  for (const Point2D& q : p.reference) ref.push_back({q.x, q.y});
  e["jump_points"] = std::move(jp);
  e["reference"] = std::move(ref);
  if (!p.expanded.empty()) {
    nlohmann::json ex = nlohmann::json::array();
    for (const Cell& c : p.expanded) ex.push_back({c.x, c.y});
    e["expanded"] = std::move(ex);
  }
  return e;
}

}  // namespace

std::string trace_json(const config::Scenario& s, const sim::EpisodeResult& r,
                       const sim::EpisodeResult* without_movers) {
  nlohmann::json j;
  j["format"] = "gridnav-trace-1";
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["result"] = outcome(r);
  j["world"] = world_json(s.world);
  j["start"] = {s.episode.start.x, s.episode.start.y, s.episode.start.yaw};
  j["goal"] = {s.episode.goal.x, s.episode.goal.y};
  j["robot_radius"] = s.navigator.dwa.robot.radius;
  if (!s.navigator.dwa.robot.footprint.empty()) {  // a polygon robot: its outline in the robot frame
    nlohmann::json fp = nlohmann::json::array();
    for (const Point2D& v : s.navigator.dwa.robot.footprint) fp.push_back({v.x, v.y});
    j["robot_footprint"] = std::move(fp);
  }
  j["navigator"] = {{"sensor_range", s.navigator.sensor_range},
                    {"lookahead", s.navigator.lookahead},
                    {"dt", s.navigator.dwa.dt},
                    {"predict_time", s.navigator.dwa.predict_time},
                    {"v_max", s.navigator.dwa.robot.v_max},
                    {"omega_max", s.navigator.dwa.robot.omega_max}};
  nlohmann::json steps = nlohmann::json::array();
  for (const sim::TraceStep& t : r.trace) steps.push_back(step_json(t));
  j["trace"] = std::move(steps);
  nlohmann::json plans = nlohmann::json::array();
  for (const sim::PlanRecord& p : r.plans) plans.push_back(plan_json(p));
  j["plans"] = std::move(plans);
  if (without_movers) {
    nlohmann::json base = nlohmann::json::array();
    for (const sim::TraceStep& t : without_movers->trace)
      base.push_back({t.t, t.command.v, t.command.omega, t.pose.x, t.pose.y});
    j["without_movers"] = std::move(base);
  }
  return j.dump();
}

}  // namespace gridnav::report
