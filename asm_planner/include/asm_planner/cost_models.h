/// @file cost_models.h
/// The edge evaluator interface the search calls, and the evaluators that need no motion
/// planner: the geometric proxy (straight-line driving) and seeded random costs (for tests).
#pragma once

#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/plan.h"
#include "asm_planner/state_table.h"

namespace asm_planner
{
/// Where the robot stands: START (its start pose) or component * K + approach.
constexpr int START_POSITION = -1;
/// Base graph: the robot's position is not part of the state.
constexpr int ANY_POSITION = -2;

/// One edge to evaluate: install `component` from approach `approach` into `source`, the robot
/// starting at `from_position`.
struct EdgeQuery
{
  const Word* source = nullptr;
  int component = -1;
  int approach = 0;
  int from_position = START_POSITION;
  /// Repair and re-plan: the robot stands here instead of at `from_position` (not cached).
  const Pose2D* from_pose = nullptr;
  /// Repair: the robot already carries the component from `from_pose`; RetrieveComponent is
  /// done and only the carrying drive and the installation remain.
  bool carrying = false;
  /// With `from_pose`: where the structure stands now (the last RepositionStructure's offset).
  /// The drives are planned round it there, the carrying drive round where the step's own
  /// RepositionStructure (if any) will put it. Without `from_pose` (the cached evaluations of
  /// a search) ignored: the structure stands at the goal's placement.
  StructureOffset structure{};
  /// When impassable, also find out whether for good (EdgeCost::lasting): for a carrying drive
  /// that is not found, one more drive with the stored components gone. Asked by a search that
  /// prunes dead ends; without it `lasting` may stay false where it could be true.
  bool lasting = false;
};

/// The evaluation of an edge: feasible with a cost, its parts and the parameters the executive
/// needs, or impassable with the sub-task that failed and why.
struct EdgeCost
{
  bool feasible = true;
  double cost = 0.0;
  double drive_to_storage = 0.0;  ///< RetrieveComponent drive (m)
  double drive_to_install = 0.0;  ///< carrying drive to the approach pose (m)
  double manipulation = 0.0;      ///< grasp + install
  double clearance = 0.0;         ///< smallest obstacle clearance along the drives (m; 0: unknown)
  std::string
      failed_subtask;  ///< RetrieveComponent, BraceStructure, RepositionStructure, InstallComponent
  std::string reason;  ///< why it is impassable (sub-task, where)
  /// Impassable for good: the same installation into any structure holding this one stays
  /// impassable (what blocks it is the structure, the room or the geometry, not a stored
  /// component that may leave its slot). The search prunes with it (DeadEnds). false when
  /// unknown (EdgeQuery::lasting not asked, or evaluations loaded from a file).
  bool lasting = false;
  std::vector<Pose2D> retrieve_path;  ///< Goto waypoints: robot position -> pick pose at the slot
  std::vector<Pose2D> install_path;   ///< Goto waypoints: pick pose -> approach pose (carrying)
  CraneStep brace;                    ///< BraceStructure
  CraneStep reposition;               ///< RepositionStructure
};

/// Evaluates edges. Implementations must be deterministic functions of the query.
class EdgeCostModel
{
 public:
  virtual ~EdgeCostModel() = default;
  /// Evaluates one edge.
  virtual EdgeCost evaluate(const EdgeQuery& query) = 0;
  /// A lower bound on the cost of every edge that installs `component` (admissible heuristic).
  virtual double lowerBound(int component) const = 0;
  /// Split bound for the state-dependent heuristic: every edge installing `component` with the
  /// robot at `from_position` costs at least retrieveLowerBound(from_position, component) +
  /// installLowerBound(component). The defaults put the whole bound in the second part.
  virtual double retrieveLowerBound(int /*from_position*/, int /*component*/) const { return 0.0; }
  virtual double installLowerBound(int component) const { return lowerBound(component); }
  /// A lower bound on the cost still to pay from `state` on that no per-component bound covers
  /// (e.g. crane steps); consistent: it drops by at most an edge's extra cost along the edge.
  virtual double stateLowerBound(const Word* /*state*/) const { return 0.0; }
  /// retrieveLowerBound from an arbitrary robot pose (re-plan from where the robot stopped).
  virtual double retrieveLowerBoundFromPose(const Pose2D& /*pose*/, int /*component*/) const
  {
    return 0.0;
  }
  /// Short name for reports ("proxy", "random", "motion").
  virtual std::string name() const = 0;

  /// Takes an obstacle observed during execution into account from now on. Returns how many
  /// cached evaluations it invalidated. The default ignores it (models without geometry).
  virtual std::size_t addObstacle(const ObstacleSpec& /*obstacle*/) { return 0; }
  /// Plans one drive of the robot (carrying component `carried` unless -1) from `from` to `to`
  /// with the partial structure `state` as obstacle, standing where `structure` says, for
  /// setup tasks. The path goes into `retrieve_path`, its length into `drive_to_storage`;
  /// infeasible with a reason when there is none. The default drives straight.
  virtual EdgeCost evaluateDrive(const Word* state, const Pose2D& from, const Pose2D& to,
                                 int carried, const StructureOffset& structure);
  /// The way back along `drive` (a carrying drive the robot was on, from its start; see
  /// retracePath in drive_planner.h) from `from`, checked with the partial structure `state`
  /// and component `carried` held as for approach `approach`, the structure standing where
  /// `structure` says, for a ReturnComponent that finds no path of its own (the way in is a
  /// way out). The path goes into `retrieve_path`, its length into `drive_to_storage`;
  /// infeasible with a reason naming the motion that collides. The default accepts it
  /// unchecked.
  virtual EdgeCost evaluateRetrace(const Word* state, const Pose2D& from,
                                   const std::vector<Pose2D>& drive, int carried, int approach,
                                   const StructureOffset& structure);
  /// A necessary condition for any edge that installs `component` from now on: the robot's
  /// base can reach its pick pose from `from` with the partial structure `state`, whatever is
  /// stored (installing only adds obstacles and emptying the storage is ignored, so false is a
  /// proof that no plan from here installs it). The default assumes it can.
  virtual bool pickReachable(const Word* /*state*/, const Pose2D& /*from*/, int /*component*/)
  {
    return true;
  }
  /// Why `component` can never be installed, whatever the order: where it is installed it
  /// collides with a wall, an obstacle or an observed obstacle (only an operator can clear
  /// that). Empty when nothing is known against it; the default knows nothing.
  virtual std::string installBlocked(int /*component*/) { return {}; }
  /// Why some component not installed in `state` can never be installed, whatever the order:
  /// a proof that the robot carrying it cannot move from its pick pose to any of its approach
  /// poses (reachability.h). Empty when nothing is proved; the default proves nothing.
  virtual std::string installUnreachable(const Word* /*state*/) { return {}; }
  /// True when evaluate() is thread-safe and costly enough to run several at once (the lazy
  /// search then evaluates SearchOptions::threads edges together).
  virtual bool parallelSafe() const { return false; }
  /// Evaluator work so far: evaluations computed and answered from a cache.
  virtual uint64_t computedEvaluations() const { return 0; }
  virtual uint64_t reusedEvaluations() const { return 0; }
};

/// The robot pose a position stands for (START_POSITION: the start pose).
Pose2D positionPose(const AssemblyModel& model, int position);

/// Documented geometric proxy: straight-line drive from the robot's position to the pick pose
/// at the storage slot, then to the approach pose, plus `manipulation_cost`. With ANY_POSITION the
/// first drive is its lower bound (the nearest position the robot could come from). An approach
/// pose where the robot's footprint leaves the room or overlaps an obstacle makes the edge
/// impassable.
class GeometricProxyCost : public EdgeCostModel
{
 public:
  explicit GeometricProxyCost(const AssemblyModel& model);
  EdgeCost evaluate(const EdgeQuery& query) override;
  double lowerBound(int component) const override { return lower_bound_[component]; }
  double retrieveLowerBound(int from_position, int component) const override;
  double installLowerBound(int component) const override { return install_bound_[component]; }
  double retrieveLowerBoundFromPose(const Pose2D& pose, int component) const override;
  std::string name() const override { return "proxy"; }

 private:
  const AssemblyModel& model_;
  std::vector<double> nearest_to_storage_;  ///< per component: min drive from any position
  std::vector<double> lower_bound_;
  std::vector<double> install_bound_;  ///< per component: min drive pick -> approach + manipulation
  std::vector<std::string> approach_blocked_;  ///< per position: why it is unusable ("" if free)
};

/// Seeded pseudo-random costs in [1, 2) as a function of (seed, source state, component,
/// approach, position): for testing the search against Dijkstra.
class RandomCost : public EdgeCostModel
{
 public:
  RandomCost(int words, unsigned seed) : words_(words), seed_(seed) {}
  EdgeCost evaluate(const EdgeQuery& query) override;
  double lowerBound(int) const override { return 1.0; }
  std::string name() const override { return "random"; }

 private:
  int words_;
  unsigned seed_;
};

}  // namespace asm_planner
