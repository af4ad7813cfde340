/// @file sim_world.h
/// The simulated assembly world: room, components, the skid-steer mobile manipulator, the crane,
/// markers and faults, advanced by step(dt) with an injected time step (no wall clock inside).
/// One behaviour runs at a time (the later sim_node wraps each kind as an action server).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_sim/collision_world.h"
#include "asm_sim/fault.h"
#include "asm_sim/sim_types.h"

namespace asm_sim
{
/// One component's simulated state.
struct ComponentState
{
  ComponentLocation location = ComponentLocation::STORED;
  BodyPose pose;  ///< world frame (box centre)
  int body = -1;  ///< CollisionWorld id
};

/// A visual marker: on the middle of one side face of a component, facing outwards.
struct Marker
{
  int id = 0;  ///< component * 4 + side (0: +x face, 1: +y, 2: -x, 3: -y of the component)
  std::array<double, 3> position{{0, 0, 0}};  ///< world
  std::array<double, 2> normal{{1, 0}};       ///< outward, world (planar)
};

/// The simulator. Deterministic: the same goal, config, seed and sequence of calls give the
/// same states bit for bit.
class SimWorld
{
 public:
  /// Builds the world of a validated goal; `seed` seeds every random effect.
  SimWorld(const asm_planner::GoalSpec& goal, const SimConfig& config = SimConfig(),
           uint64_t seed = 0);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// @name Behaviours: start one (a running one is PREEMPTED), then step(dt) until done().
  /// Each start returns the state right after starting (FAILED at once on bad requests or ESTOP).
  ///@{
  const BehaviourState& startGoto(const GotoRequest& request);
  const BehaviourState& startAlign(const AlignRequest& request);
  const BehaviourState& startManipulate(const ManipulateRequest& request);
  const BehaviourState& startBrace(const BraceRequest& request);
  const BehaviourState& startReposition(const RepositionRequest& request);
  /// Stops the running behaviour (FAILED, PREEMPTED); the base brakes.
  void preempt();
  /// State of the current (or last) behaviour.
  const BehaviourState& behaviour() const { return state_; }
  /// Final state of the behaviour before the current one (e.g. PREEMPTED by it).
  const BehaviourState& previousBehaviour() const { return previous_; }
  ///@}

  /// Advances the world by `dt` seconds (in substeps of at most config.max_substep).
  void step(double dt);
  /// Steps by `dt` until the running behaviour is done or `max_time` simulated seconds passed.
  const BehaviourState& runUntilDone(double dt, double max_time);

  /// @name Faults
  ///@{
  /// Injects a fault; returns its id (index into faults()).
  int injectFault(const Fault& fault);
  /// Every injected fault and what it did (index = fault id).
  const std::vector<FaultRecord>& faults() const { return faults_; }
  /// Ends an ESTOP that has no duration.
  void clearEstop();
  /// True while an emergency stop holds everything.
  bool estopActive() const;
  ///@}

  /// @name State
  ///@{
  /// Simulated time (s): the sum of the step() time steps.
  double time() const { return time_; }
  /// Number of step() calls so far.
  long stepCount() const { return step_count_; }
  /// step(dt) calls that began while a behaviour ran (FaultTrigger::AT_BEHAVIOUR_STEP).
  long behaviourStepCount() const { return behaviour_steps_; }
  /// The goal's components and geometry.
  const asm_planner::AssemblyModel& model() const { return *model_; }
  /// The model constants in use (max_speed filled in from the goal).
  const SimConfig& config() const { return config_; }
  /// Ground truth of the base (frame `sim/base_link` in `world`).
  const Pose2D& truePose() const { return truth_; }
  /// What the robot believes (odometry, `base_link` in `world`).
  const Pose2D& odomPose() const { return odom_; }
  /// Current body velocities (truth): forward speed, yaw rate.
  std::pair<double, double> velocity() const { return {v_actual_, w_actual_}; }
  /// Puts the base at `pose` (truth and odometry), at rest. For set-up and tests.
  void resetRobot(const Pose2D& pose);
  /// Overwrites the odometry estimate only (an initial-pose error; for set-up and tests).
  void setOdomPose(const Pose2D& pose) { odom_ = pose; }
  /// State of component i (model index).
  const ComponentState& component(int i) const { return components_[i]; }
  /// The component the gripper holds, or -1.
  int carried() const { return carried_; }
  /// The arm turns the carried component to be held for installing from `approach` (the
  /// grasp's approach was a guess). Kinematic, no collision check; false when nothing is carried
  /// or `approach` is not one of its approaches.
  bool reorientCarried(int approach);
  /// The braced component, or -1.
  int braced() const { return braced_; }
  /// Pose of the `structure` frame in `world` (the goal's placement moved by repositions).
  const Pose2D& structurePlacement() const { return placement_; }
  /// The world pose of an install pose given in the `structure` frame.
  BodyPose structureToWorld(const std::array<double, 4>& pose) const;
  /// Connections made so far (component index pairs, smaller first, in the order made).
  const std::vector<std::pair<int, int>>& connections() const { return connections_; }
  /// The Bullet world (bodies, contact and ray tests).
  CollisionWorld& collision() { return *collision_; }
  const CollisionWorld& collision() const { return *collision_; }
  /// CollisionWorld id of the robot base.
  int robotBody() const { return robot_body_; }
  /// Adds a static box obstacle (world), e.g. one that a test or a fault puts on the path.
  int addObstacle(const asm_planner::ObstacleSpec& obstacle);
  /// Bodies the robot (base and carried component) at `pose` penetrates now.
  std::vector<int> robotContacts(const Pose2D& pose) const;
  ///@}

  /// @name Markers and the camera
  ///@{
  /// Marker `id` where its component is now.
  Marker marker(int id) const;
  /// Camera position on the base at `pose` (world).
  std::array<double, 3> cameraPosition(const Pose2D& pose) const;
  /// Of `ids`, those the camera at the true pose sees: in range and field of view, facing the
  /// camera, and not occluded (Bullet ray test). Ascending.
  std::vector<int> visibleMarkers(const std::vector<int>& ids) const;
  ///@}

  /// Internal state of the running behaviours (defined in the sources).
  struct Goto;
  struct Timed;

 private:
  void buildWorld();
  const BehaviourState& begin(BehaviourKind kind);
  void finish(ResultCode code, const std::string& message);
  void substep(double h);
  // base
  void stepGoto(double h);
  void driveBase(double v_cmd, double w_cmd, double h);
  /// True when the motion (v, w) would hit something within its braking distance (linear) or
  /// the next 0.16 rad, at most `turn_left` + 0.02 rad (turning in place).
  bool lookAheadBlocked(double v, double w, double remaining, std::string& what,
                        int* body = nullptr, double turn_left = M_PI) const;
  void updateCarried();
  // manipulator, crane, Align
  void stepTimed(double h);
  void completeManipulate();
  void completeBrace();
  void completeAlign();
  void stepReposition(double h);
  std::string checkGrasp(int c) const;
  // faults
  void fireNextBehaviourFaults(BehaviourKind kind);
  void updateFaults();
  void fire(FaultRecord& record);
  /// fire(), except an obstacle to place on the path ahead while no Goto runs: armed.
  void fireWhenReady(FaultRecord& record);
  bool consumeFault(FaultType type, int component, FaultRecord** record);
  bool faultActive(FaultType type) const;
  void applyDrop(FaultRecord& record);
  void addOccluders(FaultRecord& record, const std::vector<int>& markers);
  /// Where an obstacle fault without x, y goes: its `distance` ahead on the running Goto's path
  /// (straight ahead without one), or on the goal of a path too short for that; none when even
  /// the goal is so near that the box would overlap the robot or its load.
  std::optional<Pose2D> obstacleAhead(const Fault& fault) const;
  /// Reach of the robot ahead of its centre: half its length, or the carried component's far
  /// edge.
  double reachAhead() const;
  /// How far ahead of the robot's centre an obstacle asked `distance` ahead goes: at least
  /// 0.3 m past the front of the robot, or of what it carries.
  double aheadDistance(double distance) const;
  void setComponentPose(int c, const BodyPose& pose);
  int componentIndex(const std::string& id) const;

  std::unique_ptr<asm_planner::AssemblyModel> model_;
  SimConfig config_;
  Rng rng_;
  std::unique_ptr<CollisionWorld> collision_;
  double time_ = 0.0;
  long step_count_ = 0;
  long behaviour_steps_ = 0;
  // base
  Pose2D truth_, odom_;
  double v_cmd_ = 0.0, w_cmd_ = 0.0;  ///< commanded (after acceleration limits)
  double v_actual_ = 0.0, w_actual_ = 0.0;
  std::array<double, 2> slip_bias_{{0.0, 0.0}};
  double travelled_ = 0.0;  ///< since the localiser's last fix (SimConfig::localise_every)
  /// The believed pose's position error (std, m) at its last correction (Align, localiser fix)
  /// and the travel since then: it grows by SimConfig::drift_per_m along the way.
  double belief_std_ = 0.0;
  double belief_travel_ = 0.0;
  int robot_body_ = -1;
  // components, crane
  std::vector<ComponentState> components_;
  int carried_ = -1;
  double carried_yaw_ = 0.0;  ///< relative to the heading
  int braced_ = -1;
  Pose2D placement_;
  std::vector<std::pair<int, int>> connections_;
  // behaviours
  BehaviourState state_;
  BehaviourState previous_;
  std::unique_ptr<Goto> goto_;
  std::unique_ptr<Timed> timed_;
  // faults
  std::vector<FaultRecord> faults_;
  std::vector<std::pair<int, int>> fault_bodies_;  ///< (fault id, body) to remove on expiry
  bool estop_ = false;
  double estop_until_ = -1.0;  ///< < 0: until clearEstop()
};

}  // namespace asm_sim
