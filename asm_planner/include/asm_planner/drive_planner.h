/// @file drive_planner.h
/// SE(2) drives of the robot base through a MotionWorld (skid-steer or holonomic motions): the
/// first free path of a fixed candidate list (the direct segment, backing out / approaching
/// straight, turning in place), else OMPL RRTConnect with path simplification, seeded per query so
/// that a drive is a deterministic function of (world, scene, start, goal, seed). See
/// README.motion.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "asm_planner/motion_world.h"

namespace asm_planner
{
/// Options of the drive planner.
struct DriveOptions
{
  double resolution = 0.04;  ///< max displacement of any footprint point between checks (m)
  /// Motions are proven free between their checks, not only at them (motionFree()): every pose
  /// of a motion is free, or overlaps what it touches by at most this much (m). A pose checked
  /// with the robot grown by g (MotionWorld::setInflation) covers every pose within g of
  /// footprint travel of it; an interval whose ends do not cover it is halved until they do or
  /// until g is this small. Checking the samples alone let a drive turn a beam's corner 1.5 mm
  /// into a box lying between two of them (campaign run 31: the simulator refused the drive,
  /// three times). 0: the samples alone.
  double sweep_tolerance = 0.001;
  unsigned max_iterations = 4000;  ///< RRTConnect iteration budget (the deterministic limit)
  double time_limit = 0.2;         ///< RRTConnect wall-clock guard (s); only hit when overloaded
  double clearance_step = 0.1;     ///< spacing of the clearance samples along a path (m)
  double clearance_cap = 1.0;      ///< clearances are reported up to this value (m)
  double grid_resolution = 0.1;    ///< cell size of the connectivity pre-check (m; <= 0: off)
  /// Skid-steer motions (the default): the base turns in place and drives along its heading,
  /// as the ATRV-2 (and asm_sim's Goto controller) does; false: the paper's holonomic motions.
  bool skid_steer = true;
  /// Skid-steer: the longest segment driven backwards (longer: turn round first), as asm_sim.
  double max_reverse = 1.5;
  /// Skid-steer: drives start by backing out this far straight and end by driving in this far
  /// straight along the goal's yaw, when there is room (m; 0: off).
  double dock_distance = 0.6;
  /// Drives keep DRIVE_MARGIN (motion_world.h) of clearance round the robot and the carried
  /// component everywhere but at their ends: the docking segments, and poses whose centre is
  /// within margin_exempt_radius of the ends of the stretch between them (of the start and goal
  /// when there are no docking segments), where the robot must come close to what it docks at.
  /// A drive that cannot keep the margin is planned again keeping it from walls and obstacles
  /// (the goal's and observed ones) only, at true size against the structure and the storage;
  /// one that cannot keep it from a wall or an obstacle either is not found. (It used to be
  /// planned at true size: such drives passed the four-square cabinet with a beam 1 cm off it,
  /// and the simulator's base, which stops 3 cm short of anything, was BLOCKED there every time.)
  /// Off by default (the tightest feasible drives); planner_node's ~drive_margin turns it on for
  /// execution in the simulator, whose base drifts off the planned path.
  bool drive_margin = false;
  /// With drive_margin: a drive that cannot keep the margin is planned again at true size
  /// against the structure and the storage (see drive_margin). False: it is not, and every
  /// drive keeps the margin from everything between its docking segments (but near their ends).
  /// The re-plan's lattice fallback anywhere sets it (LatticeFallback): its lattice finds the
  /// narrow drives keeping the margin, and with the tight ones as well its plan for campaign
  /// run 43 carried a beam past a beam of the structure 3 mm off it, where the drifting base
  /// wedged it, and the beam was lost; without them it finds an order that needs none, and the
  /// run completes.
  bool tight_against_structure = true;
  /// See drive_margin (m).
  double margin_exempt_radius = 0.4;
  /// With drive_margin: the clearance every pose keeps from walls and obstacles (the goal's and
  /// observed ones), the docking segments and the ends of a drive included (m; 0: off, the
  /// default: see asm_planner/README.md "fixed_clearance" for what 3 cm did; the planner sets
  /// it on its MotionWorld, MotionWorld::setFixedClearance). The simulator stops a base short
  /// of contact and a drifting base's believed pose is a centimetre or so off: a turn in place
  /// planned to pass a corner 5 mm from a wall was refused there every time, and the robot stood
  /// wedged (campaign run 28). A start closer than this is left by an escape (escape_distance)
  /// that turns no corner nearer to the wall. The drives that keep the margin from walls and
  /// obstacles only (see drive_margin) keep this clearance from the structure and the storage
  /// between their ends (a beam planned to thread past a node with its 1 cm CARRY_MARGIN was
  /// BLOCKED by it again and again, repairs included).
  double fixed_clearance = 0.0;
  /// A start pose in collision (odometry drift put the believed pose a few centimetres into
  /// what the robot stopped short of) is left by a short escape: a turn in place of at most 90
  /// degrees (15 degree steps) and a straight drive back or forward of at most this far (m,
  /// 5 cm steps), the least motion first. The escape goes no deeper into what the start
  /// overlaps (the robot shrunk by the start's overlap, found in 1 cm steps up to
  /// escape_overlap, stays clear of it), touches nothing else and ends free. The drive is
  /// planned from the escape's end; plan() tries up to 3 escapes, planOneOff() one per seed.
  /// 0: such a start is refused.
  double escape_distance = 0.5;
  /// See escape_distance (m): a start deeper in collision than this is refused.
  double escape_overlap = 0.1;
  /// Skid-steer: when RRTConnect finds nothing, the skid-steer lattice search of the
  /// reachability check (reachability.h: turns in place between 16 headings and straight
  /// drives along them on a 5 cm lattice, exhaustive at that resolution) looks for the drive,
  /// at most this many lattice states (600,000: about 0.3 s when it finds nothing); its path is
  /// simplified as RRTConnect's are. A carried beam often passes a box or a gap only along one
  /// line, which uniform samples miss. Its drives keep DRIVE_MARGIN from everything between
  /// their ends (with or without drive_margin) and 2 cm from walls and obstacles near them.
  /// 0 (the default): off. It plans the four squares in a quarter of the time, but the loop
  /// then fails (its drives are the tightest the margin allows, past the cabinet and the
  /// pillar, and a drifting base is BLOCKED there): see asm_planner/README.md.
  uint64_t lattice_states = 0;
  /// With lattice_states: the lattice rescues only drives that pass an obstacle observed during
  /// execution (the robot, with what it carries, within LATTICE_NEAR_OBSERVED of one), and only
  /// for that stretch: the drive is the lattice's path from the waypoint before it first comes
  /// near an observed obstacle to the one after it last leaves, joined to the drive's ends by
  /// the candidates or RRTConnect (no lattice); a lattice path that passes no observed obstacle,
  /// or whose ends cannot be joined so, is not used. A box dropped in a storage lane leaves a
  /// beam one narrow line past it, which uniform samples miss; the rest of such a drive is an
  /// ordinary one, where the lattice's tight drives (past the pillar and the structure's east
  /// side) were BLOCKED again and again in the loop. planner_node's lattice re-plan fallback
  /// (~replan_lattice_states) sets it. Off by default.
  bool lattice_observed_only = false;
  /// Skid-steer, lattice_states 0: a drive that brings a carried component back to its slot
  /// (planReturn(): the ReturnComponent of a re-plan's setup) that none of planOneOff()'s
  /// seeds finds is looked for by the skid-steer lattice search, at most this many states
  /// (about 1 s when it finds nothing). It is planned once, from where the robot stopped, and
  /// without it the component stays in the gripper when the operator is asked, counted lost:
  /// a tight drive is worth trying there, which is not so for the search's thousands of
  /// drives. 0: off.
  uint64_t return_lattice_states = 2000000;
};

/// DriveOptions::lattice_observed_only: how close to an observed obstacle the robot (its
/// footprint radius, with what it carries) comes on a stretch of a lattice path that counts as
/// passing it (m).
constexpr double LATTICE_NEAR_OBSERVED = 0.3;

/// Most lattice states a caller may ask for (DriveOptions::lattice_states; ~10 minutes).
constexpr uint64_t MAX_LATTICE_STATES = 100000000;

/// How the base moves along one waypoint segment a -> b under the skid-steer model (the
/// contract of a Goto's waypoints, shared with asm_sim): it turns in place from a.yaw to
/// `heading`, drives straight to b (backwards when `reverse`), then turns in place to b.yaw.
/// A segment is driven backwards when both waypoint yaws face away from it and it is at most
/// `max_reverse` long. A zero-length segment only turns.
struct SegmentMotion
{
  double heading = 0.0;     ///< yaw while driving (rad)
  bool reverse = false;     ///< driven backwards
  double turn_start = 0.0;  ///< signed turn at a (rad, the shorter way)
  double length = 0.0;      ///< straight drive (m)
  double turn_end = 0.0;    ///< signed turn at b (rad, the shorter way)
};

/// The skid-steer motion of the segment a -> b.
SegmentMotion segmentMotion(const Pose2D& a, const Pose2D& b, double max_reverse);

/// A motion a -> b prepared once for its many samples (DrivePlanner::prepare): the skid-steer
/// motion and the lengths its interpolation needs, so that sampling it costs no trigonometry.
struct PreparedMotion
{
  Pose2D a;
  Pose2D b;
  SegmentMotion motion;            ///< skid-steer only
  double radius = 0.0;             ///< the world's footprint radius when prepared
  double turn_start_length = 0.0;  ///< skid-steer: |turn_start| * max(radius, 1 mm)
  double turn_end_length = 0.0;    ///< skid-steer: |turn_end| * max(radius, 1 mm)
  double total = 0.0;              ///< skid-steer: the three lengths' sum
  double yaw_change = 0.0;         ///< holonomic: b.yaw - a.yaw along the shorter arc
};

/// The way back along `drive` (waypoints, start first, under the skid-steer contract) for a
/// robot standing at `from` on it or near it: from the nearest segment back to the drive's
/// start, every segment in reverse order and driven with the heading it was driven with (so
/// backwards where it was driven forwards, in pieces of at most `piece` metres, below
/// `max_reverse`), the turns at its waypoints undone in place, ending at drive.front() with its
/// yaw. The motion sweeps what the drive swept. `from` first; empty when `drive` has fewer than
/// two poses.
std::vector<Pose2D> retracePath(const Pose2D& from, const std::vector<Pose2D>& drive,
                                double max_reverse, double piece = 1.0);

/// A planned drive.
struct DriveResult
{
  bool found = false;
  bool sampled = false;      ///< RRTConnect found it (else a candidate or detour: no sampling)
  std::vector<Pose2D> path;  ///< start first, goal last
  double length = 0.0;       ///< planar length of the path, at least |goal - start|
  double clearance = 0.0;    ///< min(cap, smallest base clearance over the samples)
  double seconds = 0.0;      ///< planning time (not part of the deterministic result)
  /// Why no path (deterministic text): "start pose (x, y) collides with ...", "goal pose ...",
  /// "no free corridor ...", "RRTConnect: none in N iterations".
  std::string reason;
  /// Not found because sampling found nothing (or nothing the base can drive): another seed
  /// may find a path, unlike a start or goal in collision or no free corridor.
  bool sampling_failed = false;
};

/// Seeds DrivePlanner::planOneOff tries at most.
constexpr int ONE_OFF_ATTEMPTS = 8;

/// Drive planner over one MotionWorld. The robot moves between consecutive waypoints by
/// interpolating the position linearly and the yaw along the shorter arc (holonomic, as in the
/// paper); every motion is checked densely with the world's current scene.
///
/// Threading rule: a DrivePlanner (its OMPL SpaceInformation, planner and validity checker)
/// and its MotionWorld are used by one thread at a time; use one pair per thread.
class DrivePlanner
{
 public:
  /// The world must outlive the planner; its scene may change between plan() calls.
  explicit DrivePlanner(MotionWorld& world, const DriveOptions& options = DriveOptions());
  ~DrivePlanner();
  DrivePlanner(const DrivePlanner&) = delete;
  DrivePlanner& operator=(const DrivePlanner&) = delete;

  const DriveOptions& options() const { return options_; }
  MotionWorld& world() { return world_; }
  const MotionWorld& world() const { return world_; }

  /// Plans from `start` to `goal` in the world's current scene: pose checks, the fixed
  /// candidates, the connectivity pre-check, detours round the installed structure, then
  /// RRTConnect; `seed` seeds every random choice (its sampler and the path simplifier).
  DriveResult plan(const Pose2D& start, const Pose2D& goal, uint32_t seed);

  /// plan() for a drive that is planned once, from where the robot stands (setup tasks, and
  /// the first drive of a repair or a re-plan), not one of a search's many queries: when
  /// sampling finds nothing, up to `attempts` seeds derived from `seed` are tried. The reason
  /// of a failure is the last attempt's. A start in collision is left by one escape per
  /// attempt, the k-th attempt by the k-th escape (DriveOptions::escape_distance).
  DriveResult planOneOff(const Pose2D& start, const Pose2D& goal, uint32_t seed,
                         int attempts = ONE_OFF_ATTEMPTS);
  /// planOneOff() for a drive that brings a carried component back to its slot; when it finds
  /// nothing, once more with the skid-steer lattice (DriveOptions::return_lattice_states).
  DriveResult planReturn(const Pose2D& start, const Pose2D& goal, uint32_t seed);

  /// True when `pose` keeps the robot's centre in the room and collides with nothing.
  bool poseFree(const Pose2D& pose) const;
  /// True when the interpolated motion a -> b is free (a itself is not checked): its poses every
  /// DriveOptions::resolution of footprint travel are free, and so is every pose between them
  /// to within DriveOptions::sweep_tolerance (see there).
  bool motionFree(const Pose2D& a, const Pose2D& b) const;
  /// The sweep check of motionFree() (DriveOptions::sweep_tolerance) for the motion `m` whose
  /// poses at the fractions i / n (i = 1..n) are known free: true when every pose between them
  /// is free too (the first interval only when m.a is free). False sets `last_valid` (when
  /// given) to the fraction where the first interval not proven free begins.
  bool sweepFree(const PreparedMotion& m, int n, double* last_valid = nullptr) const;
  /// The first motion path[i-1] -> path[i] of `path` that collides, as i; 0 when none does. A
  /// start in collision (a robot stopped against what it touched) may be left as an escape
  /// leaves it (DriveOptions::escape_distance): the motions until the first free pose go no
  /// deeper into what the start overlaps, at most escape_overlap, and touch nothing else.
  std::size_t firstCollision(const std::vector<Pose2D>& path) const;
  /// min(cap, smallest base clearance at samples every `clearance_step` along the path).
  double pathClearance(const std::vector<Pose2D>& path, double cap) const;

  /// The pose at fraction t in [0, 1] of the motion a -> b (skid-steer: turn, drive, turn, by
  /// arc length with one radian counted as `radius` metres; holonomic: linear, yaw along the
  /// shorter arc).
  Pose2D interpolate(const Pose2D& a, const Pose2D& b, double t) const;
  /// Poses checked along the motion a -> b so that no footprint point moves more than `step`.
  int steps(const Pose2D& a, const Pose2D& b, double step) const;
  /// The motion a -> b in the world's current scene, for interpolate() and steps() below.
  PreparedMotion prepare(const Pose2D& a, const Pose2D& b) const;
  /// interpolate(m.a, m.b, t), bit for bit.
  Pose2D interpolate(const PreparedMotion& m, double t) const;
  /// steps(m.a, m.b, step), bit for bit.
  int steps(const PreparedMotion& m, double step) const;
  /// The longest distance any footprint point moves along the motion `m` (m; translation plus
  /// the footprint radius times the rotation). Every point moves at most displacement(m) times
  /// dt between the fractions t and t + dt of interpolate().
  double displacement(const PreparedMotion& m) const;
  /// Necessary condition for any path a -> b in the current scene: the centres of the base's
  /// inscribed disc connect them on a grid of DriveOptions::grid_resolution that
  /// over-approximates the free space (false is a proof that no path exists).
  bool connected(const Pose2D& a, const Pose2D& b) const;
  /// Sum of the planar segment lengths.
  static double pathLength(const std::vector<Pose2D>& path);

 private:
  struct Impl;
  class StartOverlap;

  /// plan() with at most `tries` escapes from a start in collision, beginning with the escape
  /// `first` (modulo their number).
  DriveResult planEscaping(const Pose2D& start, const Pose2D& goal, uint32_t seed,
                           std::size_t first, std::size_t tries);
  /// plan() from a start pose without the escape (DriveOptions::escape_distance).
  DriveResult planFrom(const Pose2D& start, const Pose2D& goal, uint32_t seed);
  /// The escapes from a start pose in collision, least motion first, at most `most`: each a
  /// path start -> (turned in place) -> (driven straight) (see DriveOptions::escape_distance).
  std::vector<std::vector<Pose2D>> escapes(const Pose2D& start, std::size_t most) const;
  std::vector<Pose2D> candidatePath(const Pose2D& start, const Pose2D& goal, bool detours) const;
  std::vector<Pose2D> sampledPath(const Pose2D& start, const Pose2D& goal, uint32_t seed,
                                  std::string& reason);
  /// A drive start -> goal in the current scene, the first found of: a fixed candidate, one with
  /// detours (when a corridor connects them, connected()), sampledPath(); else empty with the
  /// reason in `reason`. `sampled`: sampledPath() was tried.
  std::vector<Pose2D> firstPath(const Pose2D& start, const Pose2D& goal, uint32_t seed,
                                std::string& reason, bool& sampled);
  /// The skid-steer lattice search's path start -> goal in the current scene (its straight
  /// runs merged into waypoints, backward runs cut to max_reverse), or empty
  /// (DriveOptions::lattice_states).
  std::vector<Pose2D> latticePath(const Pose2D& start, const Pose2D& goal);
  /// DriveOptions::lattice_observed_only: the lattice path's stretch past the observed
  /// obstacles, its ends joined to the path's ends without the lattice, or empty.
  std::vector<Pose2D> observedStretch(const std::vector<Pose2D>& lattice, uint32_t seed);
  /// True when the robot at some pose of the motion a -> b comes within LATTICE_NEAR_OBSERVED
  /// of an observed obstacle (its footprint radius in the current scene round its centre).
  bool nearObserved(const Pose2D& a, const Pose2D& b) const;
  /// Skid-steer: gives every interior waypoint the heading of the segment after it (so that the
  /// base turns there exactly as a Goto controller turns between segments), keeping each
  /// segment's direction; false when the path is then no longer free (its reason in `why`).
  bool canonicalYaws(std::vector<Pose2D>& path, std::string& why, bool wide_core = false) const;

  /// True when the margin does not apply at `pose` (drive_margin: near the ends of the drive).
  bool marginExempt(const Pose2D& pose) const;
  /// sweepFree() between the free fractions t0 and t1, along which a footprint point moves at
  /// most `d`: grown by d / 2, the poses at both ends cover every pose between them; else
  /// splitFree(), until d / 2 is within the tolerance.
  bool intervalFree(const PreparedMotion& m, double t0, double t1, double d) const;
  /// intervalFree() halved: the pose in the middle is free and so are both halves.
  bool splitFree(const PreparedMotion& m, double t0, double t1, double d) const;
  /// The footprint travel between the samples of `m` at the fractions i / n when the sweep
  /// check applies to them (more than twice DriveOptions::sweep_tolerance), else 0.
  double sweepStep(const PreparedMotion& m, int n) const;
  /// Marks in near_ whether m.b and m.a, grown by d / 2, are not free; returns whether m.a is
  /// free at true size (the first interval is swept only then, see motionFree()).
  bool markEnds(const PreparedMotion& m, int n, double d) const;
  /// The sweep check of the intervals between the samples near_ marks (sweepFree()).
  bool sweptIntervals(const PreparedMotion& m, int n, double d, bool start_free,
                      double* last_valid) const;

  MotionWorld& world_;
  DriveOptions options_;
  /// The drive plan() works on: positions near which the margin is not required.
  std::vector<Pose2D> exempt_;
  /// sampledPath() may fall back on latticePath() (the first attempt of planFrom()).
  bool lattice_allowed_ = false;
  /// sweepFree()'s scratch: per sample, its grown check failed.
  mutable std::vector<char> near_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asm_planner
