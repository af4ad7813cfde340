/// @file sim_types.h
/// Plain data of the simulator: result codes, behaviour requests and states, the configuration
/// and the seeded random source. ROS-free; see asm_sim/README.md for the model behind each field.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "asm_planner/goal.h"

namespace asm_sim
{
using asm_planner::Pose2D;

/// Typed result of a behaviour (the values of asm_msgs' outcome codes for behaviours).
enum class ResultCode
{
  SUCCESS = 0,
  BLOCKED,              ///< an obstacle stands in the way; the base stopped before it
  STALLED,              ///< no progress for `stall_time` seconds
  MARKERS_NOT_VISIBLE,  ///< Align saw fewer than `min_visible` of the requested markers
  GRASP_FAILED,         ///< out of reach, away from the pick pose, or the gripper slipped
  MISALIGNED,           ///< the placed component is beyond the install tolerance
  BRACE_FAILED,         ///< the crane cannot brace / reposition (workspace, limit, refusal)
  COLLISION_STOP,       ///< the ground-truth footprint touched something
  TIMEOUT,              ///< the behaviour ran out of time
  PREEMPTED,            ///< a new behaviour or preempt() replaced it
  DROPPED,              ///< the carried component fell
  ESTOP,                ///< the emergency stop is active
};

/// Upper-case name of a code ("SUCCESS", "BLOCKED", ...).
const char* resultName(ResultCode code);

/// The behaviours the simulated robots offer (one action server each, later).
enum class BehaviourKind
{
  NONE,
  GOTO,
  ALIGN,
  MANIPULATE,
  BRACE,
  REPOSITION,
};

/// Lower-case name of a behaviour kind ("goto", ...).
const char* behaviourName(BehaviourKind kind);

/// Life cycle of a behaviour.
enum class BehaviourStatus
{
  IDLE,  ///< nothing started yet
  RUNNING,
  SUCCEEDED,
  FAILED,
};

/// What a behaviour reports after every step.
struct BehaviourState
{
  BehaviourKind kind = BehaviourKind::NONE;
  BehaviourStatus status = BehaviourStatus::IDLE;
  ResultCode code = ResultCode::SUCCESS;
  std::string message;
  double progress = 0.0;  ///< 0..1
  double started = 0.0;   ///< simulated time when it started (s)
  /// BLOCKED / COLLISION_STOP: CollisionWorld id of the body in the way (-1: none).
  int obstacle_body = -1;

  bool running() const { return status == BehaviourStatus::RUNNING; }
  bool done() const
  {
    return status == BehaviourStatus::SUCCEEDED || status == BehaviourStatus::FAILED;
  }
};

/// Goto: follow the waypoints (world frame, odometry-estimated) with the path-following controller.
struct GotoRequest
{
  std::vector<Pose2D> waypoints;     ///< the last one is the goal (its yaw is reached at the end)
  double position_tolerance = 0.05;  ///< m, on the odometry pose
  double yaw_tolerance = 0.05;       ///< rad
  double timeout = 0.0;              ///< s; 0: 3 x path length / max_speed + 20 s
};

/// Align: look for markers with the base camera and correct the odometry with them.
struct AlignRequest
{
  std::vector<int> markers;  ///< requested marker ids (component * 4 + side)
  int min_visible = 2;
};

/// What Manipulate does.
enum class ManipulateAction
{
  GRASP,    ///< take the component from where it lies (slot, floor, misplaced)
  PLACE,    ///< install the carried component at `pose` (structure frame)
  RETURN,   ///< put the carried component back into its storage slot
  RELEASE,  ///< open the gripper where it is (the component drops to the floor)
};

/// Manipulate request.
struct ManipulateRequest
{
  ManipulateAction action = ManipulateAction::GRASP;
  int component = -1;
  int approach = 0;                          ///< GRASP: approach pose it will be installed from
  std::array<double, 4> pose{{0, 0, 0, 0}};  ///< PLACE: x, y, z, yaw in the `structure` frame
  std::vector<std::string> connections;      ///< PLACE: components it connects to
};

/// Brace (the crane holds a component of the structure) or release the brace.
struct BraceRequest
{
  int component = -1;
  bool release = false;
};

/// Reposition: the crane moves the braced structure by (dx, dy).
struct RepositionRequest
{
  double dx = 0.0;
  double dy = 0.0;
};

/// A pose in 3D with yaw only (every body stays upright).
struct BodyPose
{
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double yaw = 0.0;
};

/// Where a component is.
enum class ComponentLocation
{
  STORED,     ///< in (or nudged within) its storage slot
  CARRIED,    ///< held by the manipulator
  INSTALLED,  ///< at its pose in the structure, connected
  MISPLACED,  ///< put down beyond the install tolerance: stays where it was put
  DROPPED,    ///< lying on the floor where it fell
};

/// Upper-case name of a location.
const char* locationName(ComponentLocation location);

/// Every model constant of the simulator (README, "The model").
struct SimConfig
{
  // base and controller
  double max_speed = 0.0;         ///< m/s; <= 0: the goal's manipulator.max_speed
  double max_omega = 1.0;         ///< rad/s
  double max_accel = 0.8;         ///< m/s^2 (also the braking deceleration)
  double max_alpha = 2.0;         ///< rad/s^2
  double lookahead = 0.5;         ///< pure-pursuit lookahead distance (m)
  double rotate_threshold = 0.6;  ///< |heading error| above which the base turns in place (rad)
  /// ... until the error is below this (rad). (0.1 until session 29: the base drove off its
  /// corners up to 0.1 rad off the planner's heading, a carried 2 m beam's ends swinging
  /// centimetres past where the planner checked them.)
  double rotate_exit = 0.03;
  double max_reverse = 1.5;   ///< longest segment driven backwards (longer: turn round) (m)
  double corner_angle = 1.0;  ///< sharper path corners are driven to, then turned on (rad)
  /// ... to within this distance along the path (m): the planner checked the turn at the corner.
  double corner_reach = 0.02;
  /// The base drives on until it is this close to the goal, or past it along the path (m); the
  /// request's position tolerance then decides success. (Stopping as soon as it was within the
  /// tolerance left the base up to 5 cm short, the next drive's docking segment then skewed.)
  double goal_reach = 0.01;
  double heading_gain = 2.0;     ///< turn-in-place and final-yaw gain (1/s)
  double stop_margin = 0.1;      ///< extra distance of the collision look-ahead (m)
  double rejoin_distance = 0.5;  ///< Goto: follow from the nearest waypoint segment this close (m)
  /// Goto that only turns in place (every waypoint at one place, or a single waypoint, as the
  /// executive's Redock for its yaw): the base turns where it stands when the place is within
  /// this distance (m, and at least within the request's position tolerance), rather than
  /// first driving there, which from a few centimetres to the side means turning towards the
  /// place, through yaws the planner never checked.
  double turn_rejoin = 0.1;
  double max_backup = 0.5;       ///< a blocked Goto may back up this far to get clear (m)
  double blocked_wait = 1.0;     ///< stands this long before reporting BLOCKED (s)
  double stall_time = 3.0;       ///< no progress for this long: STALLED (s)
  double stall_progress = 0.02;  ///< progress that counts (m or rad)
  double max_substep = 0.02;     ///< step(dt) integrates in substeps no longer than this (s)
  // drift and slip
  double slip_bias_std = 0.002;  ///< per-wheel constant slip (fraction), drawn once per seed
  double slip_noise_std = 0.02;  ///< per-substep wheel slip noise (fraction)
  double turn_slip = 0.005;      ///< skid-steer yaw-rate loss while turning (fraction)
  // localiser (a map-based one, such as AMCL on the room's walls)
  /// A fix (the true pose with localise_std of noise) every this many metres travelled (turns
  /// counted at half the track per radian); 0: odometry only, corrected by Align alone.
  /// Odometry alone drifts a metre over a 40 m drive. The fix is weighed against the believed
  /// pose by their errors, as a Kalman filter does (robot_localization's EKF fusing AMCL with
  /// odometry): shortly after an Align the belief is the better of the two.
  double localise_every = 0.0;
  double localise_std = 0.02;  ///< std of a fix's position error (m; /5 in rad)
  /// Growth of the believed pose's position error with travel (m per m, /5 in rad): what the
  /// localiser's fix is weighed against.
  double drift_per_m = 0.01;
  // manipulator
  double pick_tolerance = 0.3;          ///< base distance from the pick pose to grasp (m)
  double pick_yaw_tolerance = 0.35;     ///< rad
  double install_tolerance = 0.03;      ///< position error of a placement (m)
  double install_yaw_tolerance = 0.05;  ///< rad
  double place_noise = 0.003;           ///< std of the arm's own placement error (m)
  double grasp_time = 4.0;              ///< s
  double place_time = 5.0;              ///< s
  double release_time = 2.0;            ///< s (RETURN / RELEASE)
  // camera and Align
  double camera_fov = 1.5;        ///< horizontal field of view (rad)
  double camera_range = 4.0;      ///< m
  double camera_height = 0.8;     ///< m above the floor, at the front edge of the base
  double align_time = 1.0;        ///< s
  double align_residual = 0.005;  ///< std of the odometry error left by Align (m; /5 in rad)
  // crane
  double brace_time = 3.0;   ///< s
  double crane_speed = 0.1;  ///< m/s while repositioning
};

/// Small deterministic random source (splitmix64 + Box-Muller): the same seed gives the same
/// numbers on every platform and standard library.
class Rng
{
 public:
  explicit Rng(uint64_t seed = 0) : state_(seed ^ 0x9e3779b97f4a7c15ULL) {}
  /// Uniform in [0, 1).
  double uniform();
  /// Normal with mean 0 and standard deviation `stddev`.
  double normal(double stddev);

 private:
  uint64_t state_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace asm_sim
