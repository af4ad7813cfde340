/// @file base_motion.cpp
/// The skid-steer base's Goto: pure-pursuit path following on the odometry pose, the turns in
/// place at corners and ends, BLOCKED from the look-ahead and stall detection. The wheels, the
/// localiser and the look-ahead itself are in base_drive.cpp.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "asm_planner/drive_planner.h"
#include "asm_planner/motion_world.h"
#include "sim_internal.h"

namespace asm_sim
{
namespace
{
double clamp(double v, double lo, double hi)
{
  return std::max(lo, std::min(hi, v));
}

/// Point of the path at arc length s (yaw: direction of travel of that segment).
Pose2D pointAt(const std::vector<Pose2D>& path, const std::vector<double>& cum, double s)
{
  for (size_t i = 1; i < path.size(); ++i)
  {
    const double seg = cum[i] - cum[i - 1];
    if (s <= cum[i] || i + 1 == path.size())
    {
      const double t = seg > 1e-9 ? clamp((s - cum[i - 1]) / seg, 0.0, 1.0) : 1.0;
      Pose2D p;
      p.x = path[i - 1].x + t * (path[i].x - path[i - 1].x);
      p.y = path[i - 1].y + t * (path[i].y - path[i - 1].y);
      p.yaw = std::atan2(path[i].y - path[i - 1].y, path[i].x - path[i - 1].x);
      return p;
    }
  }
  return path.back();
}

/// Arc length of the point of segment i closest to (x, y).
double projectOnSegment(const std::vector<Pose2D>& path, const std::vector<double>& cum, size_t i,
                        double x, double y, double* dist)
{
  const double ax = path[i - 1].x, ay = path[i - 1].y;
  const double ex = path[i].x - ax, ey = path[i].y - ay;
  const double len2 = ex * ex + ey * ey;
  const double t = len2 > 1e-12 ? clamp(((x - ax) * ex + (y - ay) * ey) / len2, 0.0, 1.0) : 1.0;
  *dist = std::hypot(ax + t * ex - x, ay + t * ey - y);
  return cum[i - 1] + t * (cum[i] - cum[i - 1]);
}

/// True when the base must stop at path vertex i and turn: a sharp corner or a change between
/// forward and reverse driving.
bool stopCorner(const SimWorld::Goto& g, size_t i, double corner_angle)
{
  const auto& p = g.path;
  const double a = std::atan2(p[i].y - p[i - 1].y, p[i].x - p[i - 1].x);
  const double b = std::atan2(p[i + 1].y - p[i].y, p[i + 1].x - p[i].x);
  return std::fabs(wrapAngle(b - a)) > corner_angle || g.reverse[i - 1] != g.reverse[i] ||
         !g.via[i].empty();
}

/// A turn in place within this of half a turn (rad) is turned the planner's way round, not the
/// shorter way from where the base stands.
constexpr double AMBIGUOUS_TURN = 0.5;

/// The planner's turns in place at a path vertex go the long way round: the signed sum of the
/// shorter-way turns between consecutive `yaws` (arrival heading, waypoint yaws, departure
/// heading) is not the shorter way from the first to the last. A turn straight from the first
/// to the last would sweep the other side, which no planner checked.
bool turnsTheLongWay(const std::vector<double>& yaws)
{
  double sum = 0.0;
  for (std::size_t k = 1; k < yaws.size(); ++k)
    sum += wrapAngle(yaws[k] - yaws[k - 1]);
  return yaws.size() > 2 && std::fabs(sum - wrapAngle(yaws.back() - yaws.front())) > M_PI;
}

size_t segmentAt(const std::vector<double>& cum, double s)
{
  for (size_t i = 1; i < cum.size(); ++i)
    if (s < cum[i] - 1e-9)
      return i;
  return cum.size() - 1;
}
}  // namespace

const BehaviourState& SimWorld::startGoto(const GotoRequest& request)
{
  begin(BehaviourKind::GOTO);
  if (!state_.running())
    return state_;
  if (request.waypoints.empty())
  {
    finish(ResultCode::BLOCKED, "goto: no waypoints");
    return state_;
  }
  goto_.reset(new Goto);
  Goto& g = *goto_;
  g.request = request;
  g.path.push_back(odom_);
  // Rejoin the path where the robot stands: follow it from the end of the waypoint segment
  // nearest to the odometry pose when that is within rejoin_distance (a retry after a stop
  // mid-path, or a start a few centimetres off the first waypoint), rather than driving back to
  // the first waypoint along a segment no planner checked.
  const auto& w = request.waypoints;
  std::size_t first = 0;
  double nearest = config_.rejoin_distance;
  for (std::size_t k = 0; k + 1 < w.size(); ++k)
  {
    const double dx = w[k + 1].x - w[k].x, dy = w[k + 1].y - w[k].y;
    const double len2 = dx * dx + dy * dy;
    const double t =
        len2 > 0.0
            ? std::clamp(((odom_.x - w[k].x) * dx + (odom_.y - w[k].y) * dy) / len2, 0.0, 1.0)
            : 0.0;
    const double d = std::hypot(w[k].x + t * dx - odom_.x, w[k].y + t * dy - odom_.y);
    if (d < nearest - 1e-9)
    {
      nearest = d;
      first = k + 1;
    }
  }
  // From the first waypoint at that place: the turns in place there are still to be made.
  while (first > 0 && std::hypot(w[first].x - w[first - 1].x, w[first].y - w[first - 1].y) <= 1e-6)
    --first;
  // Waypoints at one place are one path vertex, their yaws kept in order (the planner turns
  // through them there). Those within the position tolerance of the start before the path
  // leaves it (but the goal) count as reached, their yaws kept as the start's: the base stands
  // where the path starts (docked, a few centimetres off), and turning to face such a point
  // first would be up to half a turn in place, next to what it docked at, that no planner
  // checked.
  std::vector<std::vector<double>> yaws{{odom_.yaw}};
  // Where the planner had the start, with the yaw it left it with: the last waypoint merged
  // into it, or, rejoining, the waypoint before the segment the base stands on; else the
  // base's own pose, its first segment then an approach to the path that no planner made.
  Pose2D start_place = first > 0 ? w[first - 1] : odom_;
  bool at_start = true, merged = first > 0;
  // A turn in place (every waypoint at one place; a single waypoint too, as a Redock for its
  // yaw) within turn_rejoin is turned where the base stands, its goal included.
  bool one_place = first == 0;
  for (const Pose2D& p : w)
    one_place = one_place && std::hypot(p.x - w[0].x, p.y - w[0].y) <= 1e-6;
  const double start_reach = one_place ? std::max(request.position_tolerance, config_.turn_rejoin)
                                       : request.position_tolerance;
  for (std::size_t i = first; i < w.size(); ++i)
  {
    const Pose2D& last = g.path.back();
    const bool same = g.path.size() > 1 && std::hypot(w[i].x - last.x, w[i].y - last.y) <= 1e-6;
    at_start = at_start && (i + 1 < w.size() || one_place) &&
               std::hypot(w[i].x - odom_.x, w[i].y - odom_.y) <= start_reach;
    if (same || at_start)
    {
      yaws.back().push_back(w[i].yaw);
      if (at_start)
      {
        start_place = w[i];
        merged = true;
      }
      continue;
    }
    g.path.push_back(w[i]);
    yaws.push_back({w[i].yaw});
  }
  // A turn in place merged whole: the polyline (two vertices at least) ends where it starts.
  if (g.path.size() == 1)
  {
    g.path.push_back(odom_);
    yaws.push_back({w.back().yaw});
  }
  g.path.back().yaw = request.waypoints.back().yaw;
  const std::size_t n = g.path.size();
  g.cumulative.push_back(0.0);
  std::vector<double> heading(n, 0.0);  // per segment (index of its first vertex)
  std::vector<double> depart(n, 0.0);   // the planner's turn onto it, from its start's yaw
  std::vector<char> driven(n, 0);
  for (size_t i = 1; i < n; ++i)
  {
    const double dx = g.path[i].x - g.path[i - 1].x, dy = g.path[i].y - g.path[i - 1].y;
    g.cumulative.push_back(g.cumulative.back() + std::hypot(dx, dy));
    // A segment is driven backwards when both its waypoints face away from it: the planner's
    // rule (asm_planner::segmentMotion), on the planner's segment, with the yaw the planner
    // leaves the one place with and the yaw it reaches the other with, so that the base drives
    // its paths as they were checked. (From the base's place a few centimetres off, a waypoint
    // yaw square to the segment could face the other way.)
    const Pose2D from =
        i == 1 ? start_place : Pose2D{g.path[i - 1].x, g.path[i - 1].y, yaws[i - 1].back()};
    const asm_planner::SegmentMotion m = asm_planner::segmentMotion(
        from, {g.path[i].x, g.path[i].y, yaws[i].front()}, config_.max_reverse);
    driven[i - 1] = std::hypot(dx, dy) > 1e-6;
    heading[i - 1] = m.heading;
    depart[i - 1] = m.turn_start;
    g.reverse.push_back(driven[i - 1] && m.reverse);
  }
  // The turns at each place (vertices i..j joined by segments of no length): arrival heading,
  // the waypoint yaws, departure heading. The via yaws go to its last vertex.
  g.via.assign(n, {});
  for (size_t i = 0, j = 0; i < n; i = ++j)
  {
    while (j + 1 < n && !driven[j])
      ++j;
    std::vector<double> here;
    for (size_t k = i; k <= j; ++k)
      here.insert(here.end(), yaws[k].begin(), yaws[k].end());
    std::vector<double> turns;
    // The arrival heading, but not after the base's own approach to the path (nor at the start).
    const bool arrival = i > 1 || (i == 1 && merged);
    if (arrival)
      turns.push_back(heading[i - 1]);
    turns.insert(turns.end(), here.begin(), here.end());
    if (j + 1 < n)
      turns.push_back(heading[j]);
    // A turn of nearly half a turn has no shorter way for the base, which comes to it some
    // hundredths of a radian off the planner's heading: its way is the planner's too (run 43's
    // base turned the unchecked way round at the end of a drive and swung by0_0 into bx0_0).
    auto ambiguous = [&](std::size_t k)
    { return std::fabs(wrapAngle(turns[k] - turns[k - 1])) > M_PI - AMBIGUOUS_TURN; };
    bool any_ambiguous = false;
    for (std::size_t k = 1; k < turns.size(); ++k)
      any_ambiguous = any_ambiguous || ambiguous(k);
    if (!turnsTheLongWay(turns) && !any_ambiguous)
      continue;
    // Without an arrival heading the sequence starts at here[0]: at the start the base's yaw;
    // after its own approach a yaw it comes to the shorter way, so that the first via yaw is
    // turned to the shorter way too. The departure heading is turned to by the path following,
    // the shorter way, unless that turn is nearly half a turn.
    std::size_t count = arrival ? here.size() : here.size() - 1;
    if (j + 1 < n && ambiguous(turns.size() - 1))
      ++count;
    for (std::size_t k = 1; k <= count; ++k)
    {
      // Onto the departure heading the planner's way from the yaw it left the place with
      // (rejoining at the start, the base's yaw is not that).
      const double turn =
          j + 1 < n && k + 1 == turns.size() ? depart[j] : wrapAngle(turns[k] - turns[k - 1]);
      const int way = turn >= 0.0 ? 1 : -1;
      g.via[j].push_back({turns[k], i == 1 && !arrival && k == 1 ? 0 : way});
    }
  }
  g.via_vertex = 0;
  while (g.via_vertex < n && g.via[g.via_vertex].empty())
    ++g.via_vertex;
  g.length = g.cumulative.back();
  g.turning = true;  // a skid-steer base first turns onto the path (it may stand in a tight spot)
  g.best_remaining = g.length + std::fabs(wrapAngle(g.path.back().yaw - odom_.yaw));
  g.last_progress = time_;
  g.deadline =
      time_ + (request.timeout > 0.0 ? request.timeout : 3.0 * g.length / config_.max_speed + 20.0);
  fireNextBehaviourFaults(BehaviourKind::GOTO);
  return state_;
}

void SimWorld::stepGoto(double h)
{
  Goto& g = *goto_;
  const Pose2D& end = g.path.back();
  // Progress along the path: the closest point within a window ahead (monotone).
  double best_s = g.s, best_d = 1e18;
  for (size_t i = segmentAt(g.cumulative, g.s); i < g.path.size(); ++i)
  {
    if (g.cumulative[i - 1] > g.s + 2.0)
      break;
    double d = 0.0;
    const double s = projectOnSegment(g.path, g.cumulative, i, odom_.x, odom_.y, &d);
    if (d < best_d - 1e-9)
    {
      best_d = d;
      best_s = std::max(s, g.s);
    }
  }
  g.s = best_s;
  // Within reach of a corner where the base must stop and turn: that corner is reached, and
  // the base turns in place onto the next segment (to within rotate_exit), as the planner
  // checked it. Pursuing the next segment from the corner would round it on an arc whenever
  // the turn is below rotate_threshold: 8 cm off a lattice drive past the pillar.
  for (size_t i = segmentAt(g.cumulative, g.s); i + 1 < g.path.size(); ++i)
  {
    if (g.cumulative[i] - g.s >= config_.corner_reach || !stopCorner(g, i, config_.corner_angle))
      break;
    g.s = g.cumulative[i];
    g.turning = true;
  }
  // Not past a vertex whose via yaws are still to be turned through.
  const std::size_t n = g.path.size();
  if (g.via_vertex < n && g.s > g.cumulative[g.via_vertex])
    g.s = g.cumulative[g.via_vertex];
  const bool via_here = g.via_vertex < n && (g.s >= g.cumulative[g.via_vertex] - 1e-9 ||
                                             (g.turning_final && g.via_vertex + 1 == n));
  // The via yaws the base faces (within rotate_exit) are turned to.
  while (via_here && g.via_vertex < n &&
         std::fabs(wrapAngle(g.via[g.via_vertex][g.via_done].yaw - odom_.yaw)) <
             config_.rotate_exit)
  {
    if (++g.via_done < g.via[g.via_vertex].size())
      continue;
    g.via_done = 0;
    while (++g.via_vertex < n && g.via[g.via_vertex].empty())
    {
    }
  }
  const bool via_turn = via_here && g.via_vertex < n;
  // The yaw error to the via yaw, the planner's way round (even past half a turn: the base may
  // stand up to rotate_exit short of the last via yaw when it turns on to the next).
  auto viaError = [&]()
  {
    const Goto::ViaTurn& t = g.via[g.via_vertex][g.via_done];
    double err = wrapAngle(t.yaw - odom_.yaw);
    if (t.direction > 0 && err < -config_.rotate_exit)
      err += 2.0 * M_PI;
    else if (t.direction < 0 && err > config_.rotate_exit)
      err -= 2.0 * M_PI;
    return err;
  };
  const double remaining = g.length - g.s;
  const double dist_goal = std::hypot(end.x - odom_.x, end.y - odom_.y);
  const double tol = g.request.position_tolerance;
  if (!g.turning_final && dist_goal < tol &&
      std::min(dist_goal, remaining) < std::min(config_.goal_reach, tol) && g.via_vertex + 1 >= n)
  {
    g.turning_final = true;
    g.best_remaining = std::fabs(wrapAngle(end.yaw - odom_.yaw));
    g.last_progress = time_;
  }
  double v = 0.0, w = 0.0, metric = 0.0;
  double turn_left = M_PI;  // of a turn in place (rad): its look-ahead stops there
  // The yaw rate of a turn in place onto a yaw `err` away: proportional, at 0.1 rad/s at least.
  auto turnRate = [&](double err)
  {
    const double rate = clamp(config_.heading_gain * err, -config_.max_omega, config_.max_omega);
    return std::fabs(rate) < 0.1 ? (err > 0 ? 0.1 : -0.1) : rate;
  };
  if (via_turn && !g.turning_final)
  {
    // Turn in place through the planner's yaws at this vertex, the way it turned.
    const double err = viaError();
    g.turning = true;
    metric = remaining + 0.3 * std::fabs(err);
    turn_left = std::fabs(err);
    w = turnRate(err);
  }
  else if (g.turning_final)
  {
    const double err = via_turn ? viaError() : wrapAngle(end.yaw - odom_.yaw);
    metric = std::fabs(err);
    turn_left = std::fabs(err);
    if (!via_turn && metric < g.request.yaw_tolerance && std::fabs(w_cmd_) < 0.2)
    {
      v_cmd_ = w_cmd_ = 0.0;
      v_actual_ = w_actual_ = 0.0;
      std::ostringstream msg;
      msg << "reached (" << odom_.x << ", " << odom_.y << ", " << odom_.yaw << ") (odometry)";
      finish(ResultCode::SUCCESS, msg.str());
      return;
    }
    w = turnRate(err);
    state_.progress = 0.99;
  }
  else
  {
    // Pursue the point one lookahead ahead, but not past a sharp corner (or a change between
    // forward and reverse): there the base stops and turns in place.
    const size_t seg = segmentAt(g.cumulative, g.s);
    double s_target = std::min(g.length, g.s + config_.lookahead);
    double stop_at = dist_goal;
    for (size_t i = seg; i + 1 < g.path.size() && g.cumulative[i] < s_target; ++i)
    {
      if (stopCorner(g, i, config_.corner_angle))
      {
        s_target = g.cumulative[i];
        stop_at = std::hypot(g.path[i].x - odom_.x, g.path[i].y - odom_.y);
        break;
      }
    }
    const Pose2D target = pointAt(g.path, g.cumulative, s_target);
    const bool reverse = g.reverse[seg - 1] != 0;
    const double heading = odom_.yaw + (reverse ? M_PI : 0.0);
    const double tx = target.x - odom_.x, ty = target.y - odom_.y;
    const double ld = std::max(std::hypot(tx, ty), 1e-3);
    const double alpha = wrapAngle(std::atan2(ty, tx) - heading);
    metric = remaining + 0.3 * std::fabs(alpha);
    if (std::fabs(alpha) > config_.rotate_threshold)
      g.turning = true;
    else if (std::fabs(alpha) < config_.rotate_exit)
      g.turning = false;
    if (g.turning)
    {
      w = turnRate(alpha);
      turn_left = std::fabs(alpha);
    }
    else
    {
      const double curvature = 2.0 * std::sin(alpha) / std::max(ld, 0.05);
      double speed = std::min(config_.max_speed,
                              std::sqrt(2.0 * 0.5 * config_.max_accel * std::max(0.0, stop_at)));
      speed = std::max(speed, std::min(0.05, config_.max_speed));
      speed *= 1.0 - 0.5 * std::fabs(alpha) / config_.rotate_threshold;
      w = speed * curvature;
      if (std::fabs(w) > config_.max_omega)
      {
        speed *= config_.max_omega / std::fabs(w);
        w = w > 0 ? config_.max_omega : -config_.max_omega;
      }
      v = reverse ? -speed : speed;
    }
    state_.progress = g.length > 1e-9 ? clamp(g.s / g.length, 0.0, 0.99) : 0.99;
  }
  // Collision look-ahead on the true pose (the range sensors see the real world).
  std::string what;
  int what_body = -1;
  const double v_probe = std::fabs(v_cmd_) > std::fabs(v) ? v_cmd_ : v;
  bool blocked =
      lookAheadBlocked(v_probe, w, g.turning_final ? 0.0 : remaining, what, &what_body, turn_left);
  if (blocked && !g.turning_final && std::fabs(v) > 1e-3 && std::fabs(w) > 1e-3)
  {
    // Driving on would hit something: turn onto the path in place first, if that is free.
    std::string ignored;
    // The BLOCKED timer keeps running: a base that can only back up or turn is still blocked.
    const double backup_speed = 0.15;
    const double recovery_time =
        config_.blocked_wait + config_.stall_time + config_.max_backup / backup_speed;
    if (g.backed < config_.max_backup && !lookAheadBlocked(-backup_speed, 0.0, 1.0, ignored))
    {
      // First back away a little along the heading (a skid-steer base cannot slide sideways).
      v = -backup_speed;
      w = 0.0;
      g.backed += backup_speed * h;
      g.last_progress = time_;  // recovering, not stalled
      blocked = false;
      if (g.blocked_since < 0.0)
        g.blocked_since = time_;
    }
    else if (std::fabs(v_cmd_) < 1e-3 && !lookAheadBlocked(0.0, w, 0.0, ignored))
    {
      g.turning = true;
      v = 0.0;
      w = w > 0 ? std::max(w, 0.2) : std::min(w, -0.2);
      blocked = false;
      if (g.blocked_since < 0.0)
        g.blocked_since = time_;
      if (time_ - g.blocked_since >= recovery_time)
      {
        finish(ResultCode::BLOCKED,
               "blocked by " + what + " (backing up and turning do not clear it)");
        state_.obstacle_body = what_body;
        return;
      }
    }
  }
  else if (!blocked)
    g.blocked_since = -1.0;
  if (blocked)
  {
    if (g.blocked_since < 0.0)
      g.blocked_since = time_;
    g.last_progress = time_;
    v_cmd_ = w_cmd_ = 0.0;  // emergency braking within the look-ahead distance
    v_actual_ = w_actual_ = 0.0;
    if (time_ - g.blocked_since >= config_.blocked_wait)
    {
      std::ostringstream msg;
      msg << "blocked by " << what << " at (" << truth_.x << ", " << truth_.y << ")";
      finish(ResultCode::BLOCKED, msg.str());
      state_.obstacle_body = what_body;
    }
    return;
  }
  driveBase(v, w, h);
  if (!state_.running())
    return;
  const bool turning_in_place = (g.turning || g.turning_final) && std::fabs(w_actual_) > 0.05;
  if (metric < g.best_remaining - config_.stall_progress || turning_in_place)
  {
    if (turning_in_place && metric >= g.best_remaining)
      metric = g.best_remaining;
    g.best_remaining = metric;
    g.last_progress = time_;
  }
  else if (time_ - g.last_progress > config_.stall_time)
  {
    std::ostringstream msg;
    msg << "no progress for " << config_.stall_time << " s, " << remaining << " m to go";
    finish(ResultCode::STALLED, msg.str());
    return;
  }
  if (time_ > g.deadline)
    finish(ResultCode::TIMEOUT, "goto: time limit exceeded");
}

}  // namespace asm_sim
