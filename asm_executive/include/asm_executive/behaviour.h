/// @file behaviour.h
/// The behaviour interface (what ROS action clients or test fakes implement), the factory that
/// creates behaviours, and BehaviourTask, the leaf of the task tree that runs one.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "asm_executive/clock.h"
#include "asm_executive/failure.h"
#include "asm_executive/task.h"
#include "asm_executive/types.h"
#include "asm_executive/world_state.h"

namespace asm_executive
{
/// The behaviours of the template and the setup behaviours.
enum class BehaviourKind
{
  GOTO,
  ALIGN,
  MANIPULATE,
  BRACE,
  REPOSITION,
  RETURN_COMPONENT,
  RELEASE_BRACE,
};

/// "Goto", "Align", "Manipulate", "Brace", "Reposition", "ReturnComponent", "ReleaseBrace".
const char* behaviourKindName(BehaviourKind kind);
/// Parses a behaviourKindName; false when unknown.
bool parseBehaviourKind(const std::string& name, BehaviourKind& kind);

/// What Manipulate does.
enum class ManipulateMode
{
  GRASP,    ///< pick the component up from its storage slot
  INSTALL,  ///< put it at `pose` and make `connections`
};

/// The parameters of one behaviour run; which fields matter depends on `kind`.
struct BehaviourParams
{
  BehaviourKind kind = BehaviourKind::GOTO;
  std::string subtask;  ///< the sub-task it belongs to (RetrieveComponent, ..., ReturnComponent)
  int step = -1;        ///< plan step index (-1: setup task)
  int component = -1;   ///< the step's (or setup task's) component
  std::string component_id;
  std::vector<Pose2D> waypoints;                ///< GOTO, RETURN_COMPONENT
  bool carrying = false;                        ///< GOTO: the robot holds the component
  std::vector<int> markers;                     ///< ALIGN
  ManipulateMode mode = ManipulateMode::GRASP;  ///< MANIPULATE
  Pose2D slot;  ///< MANIPULATE GRASP, RETURN_COMPONENT: the storage slot
  std::array<double, 4> pose{{0.0, 0.0, 0.0, 0.0}};  ///< MANIPULATE INSTALL: x, y, z, yaw
  std::vector<std::string> connections;              ///< MANIPULATE INSTALL
  CraneParams crane;                                 ///< BRACE, REPOSITION, RELEASE_BRACE
};

/// Short human summary of the parameters that matter for the kind.
std::string summarise(const BehaviourParams& params);

/// State of a running behaviour.
enum class BehaviourStatus
{
  RUNNING,
  SUCCEEDED,
  FAILED,
};

/// What one poll of a behaviour reports.
struct BehaviourResult
{
  BehaviourStatus status = BehaviourStatus::RUNNING;
  Failure failure;              ///< FAILED: what went wrong
  bool has_robot_pose = false;  ///< the behaviour knows where the robot is
  Pose2D robot_pose;
  double progress = 0.0;  ///< fraction done, 0 .. 1

  /// RUNNING with `progress`.
  static BehaviourResult running(double progress = 0.0);
  /// SUCCEEDED.
  static BehaviourResult succeeded();
  /// FAILED with a failure of `type`.
  static BehaviourResult failed(FailureType type, std::string message, double progress = 0.0);
};

/// A parameterisable behaviour: started once per run, then polled until it ends.
class Behaviour
{
 public:
  virtual ~Behaviour() = default;
  /// Starts a run with `params` (e.g. sends an action goal). Must not block.
  virtual void start(const BehaviourParams& params) = 0;
  /// Reports the state of the run. Must not block.
  virtual BehaviourResult poll() = 0;
  /// Stops the run (e.g. cancels the action goal). Must not block.
  virtual void halt() = 0;
};

/// Creates behaviours (ROS action clients, simulation shortcuts, test fakes).
class BehaviourFactory
{
 public:
  virtual ~BehaviourFactory() = default;
  /// A behaviour of `kind`, or nullptr when there is none (the task then fails UNAVAILABLE).
  virtual std::unique_ptr<Behaviour> create(BehaviourKind kind) = 0;
};

/// The gripper operation a behaviour asks for (InFlight::Op::NONE for drives, Aligns, crane).
InFlight::Op gripperOp(const BehaviourParams& params);

/// Leaf task: runs one behaviour. Each start creates a new behaviour from the factory. On
/// success it applies its effect to the world state; on failure it fills the failure's
/// behaviour name, robot pose, progress and carrying flag. DROPPED clears the carried component.
class BehaviourTask : public Task
{
 public:
  /// What a successful run changes in the world (grasped, installed, braced, ...).
  using Effect = std::function<void(WorldState&, const BehaviourResult&)>;

  /// `timeout` in seconds of `clock` (<= 0: none). A gripper operation (Manipulate,
  /// ReturnComponent) sets world.in_flight before it starts and calls `journal` (when set:
  /// the shell saves progress there), and clears it when the behaviour answers.
  BehaviourTask(BehaviourParams params, BehaviourFactory& factory, WorldState& world,
                const Clock& clock, double timeout = 0.0, Effect on_success = {},
                const std::function<void()>* journal = nullptr);

  /// Fills parameters from the world as the behaviour starts (e.g. a turn from where the base
  /// stands then).
  using Bind = std::function<void(BehaviourParams&, const WorldState&)>;
  /// Sets the Bind run at each start, before the goal goes out.
  void setBind(Bind bind) { bind_ = std::move(bind); }
  /// Sets what a failed run still changed in the world (a reposition stopped part-way moved
  /// the structure part of the way), applied before the failure goes to the handlers.
  void setOnFailure(Effect on_failure) { on_failure_ = std::move(on_failure); }

  /// The parameters it runs with (as bound at the last start).
  const BehaviourParams& params() const { return params_; }
  /// How many times it was started (1 + retries).
  int starts() const { return starts_; }
  std::string summary() const override;
  std::string kind() const override { return "Behaviour"; }

 protected:
  void onStart() override;
  NodeStatus onTick() override;
  void onHalt() override;
  void onReset() override;

 private:
  BehaviourParams params_;
  BehaviourFactory& factory_;
  WorldState& world_;
  const Clock& clock_;
  double timeout_;
  Effect on_success_;
  Effect on_failure_;
  Bind bind_;
  const std::function<void()>* journal_;
  std::unique_ptr<Behaviour> behaviour_;
  double started_at_ = 0.0;
  double progress_ = 0.0;
  int starts_ = 0;
};

}  // namespace asm_executive
