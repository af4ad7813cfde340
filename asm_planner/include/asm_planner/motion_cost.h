/// @file motion_cost.h
/// The motion-evaluated edge evaluator: each edge's RetrieveComponent drive, BraceStructure /
/// RepositionStructure crane step, carrying drive and InstallComponent pose, checked with FCL and
/// planned with OMPL (drive_planner.h), cached. See asm_planner/README.motion.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "asm_planner/cost_models.h"
#include "asm_planner/crane_rules.h"
#include "asm_planner/drive_planner.h"
#include "asm_planner/outcome.h"
#include "asm_planner/plan.h"

namespace asm_planner
{
/// Options of the motion evaluator (costs in metres-equivalent, like the drives).
struct MotionCostOptions
{
  unsigned seed = 0;              ///< mixed into every drive's planner seed
  double clearance_soft = 0.5;    ///< drives whose clearance is below this are penalised (m)
  double clearance_weight = 1.0;  ///< penalty per metre of clearance below clearance_soft
  double brace_cost = 1.0;        ///< added when the step needs BraceStructure
  double reposition_cost = 1.0;   ///< added when the step needs RepositionStructure
  double misalignment = 0.01;     ///< closing-joint misalignment per metre of closing beam
  DriveOptions drive;
};

/// Default options for a goal (its planner seed).
MotionCostOptions motionCostOptions(const GoalSpec& goal);

/// Edge evaluator over motion plans.
///
/// evaluate() checks, cheapest first: InstallComponent at the approach pose (the robot with the
/// carried component collides with nothing, the component's centre is within manipulator.reach
/// of the base centre, the installed component collides with no environment object),
/// BraceStructure (hook inside crane.workspace), RepositionStructure (the moved structure's
/// bounds inside crane.workspace), RetrieveComponent (drive from the robot's position to the
/// pick pose, then the lift at the pick pose) and the carrying drive to the approach pose
/// (InstallComponent). The first failure makes the edge impassable.
///
/// cost = drive_to_storage + drive_to_install + manipulation_cost
///        + clearance_weight * max(0, clearance_soft - clearance)
///        + brace_cost [brace needed] + reposition_cost [reposition needed],
/// which is never below GeometricProxyCost's cost of the same edge (drives are at least the
/// straight-line distances; with ANY_POSITION drive_to_storage is the proxy's lower bound).
///
/// Every evaluation is a deterministic function of (goal, options, observed obstacles, edge):
/// drive seeds derive from options.seed and the drive's key, never from query order.
/// Thread-safe: evaluate() may run on several threads (a pool of worlds and planners, one per
/// concurrent call; caches behind a mutex).
class MotionEdgeEvaluator : public EdgeCostModel
{
 public:
  /// An evaluator with motionCostOptions(model.goal()).
  explicit MotionEdgeEvaluator(const AssemblyModel& model);
  MotionEdgeEvaluator(const AssemblyModel& model, const MotionCostOptions& options);
  ~MotionEdgeEvaluator() override;

  EdgeCost evaluate(const EdgeQuery& query) override;
  /// A cheap lower bound of evaluate(): the same checks of the poses (approach, pick, crane) and
  /// the same crane costs, but straight lines for the drives and the clearance only at their end
  /// poses. Never above evaluate()'s cost; impassable only when evaluate() is. Not cached.
  EdgeCost bound(const EdgeQuery& query);
  /// brace_cost times a lower bound on the braces still to come (see motion_cost.cpp).
  double stateLowerBound(const Word* state) const override;
  /// GeometricProxyCost's bounds (every motion cost is at least the proxy cost), plus the
  /// clearance penalty at the component's pick pose without any structure (every edge installing
  /// it drives through that pose, whose clearance only shrinks as the structure grows).
  double lowerBound(int component) const override;
  double retrieveLowerBound(int from_position, int component) const override;
  double installLowerBound(int component) const override;
  double retrieveLowerBoundFromPose(const Pose2D& pose, int component) const override;
  std::string name() const override { return "motion"; }
  bool parallelSafe() const override { return true; }
  /// A drive between two poses (setup tasks), not cached; see EdgeCostModel::evaluateDrive.
  /// Carrying a component it is planned with DrivePlanner::planReturn (the lattice when no
  /// seed finds it: DriveOptions::return_lattice_states).
  EdgeCost evaluateDrive(const Word* state, const Pose2D& from, const Pose2D& to, int carried,
                         const StructureOffset& structure) override;
  /// Checks the retraced path with the drive planner's motion model at true size (no margin:
  /// the robot drove it, and drifted off it); see EdgeCostModel::evaluateRetrace.
  EdgeCost evaluateRetrace(const Word* state, const Pose2D& from, const std::vector<Pose2D>& drive,
                           int carried, int approach, const StructureOffset& structure) override;
  /// The drive planner's grid corridor check (DrivePlanner::connected) for the base's inscribed
  /// disc, in the scene of `state` without stored components; see EdgeCostModel::pickReachable.
  bool pickReachable(const Word* state, const Pose2D& from, int component) override;
  /// The installed box against the walls, the obstacles and the observed obstacles; see
  /// EdgeCostModel::installBlocked.
  std::string installBlocked(int component) override;
  /// checkInstallable() (the holonomic proof, at most 4 million grid states: a few seconds)
  /// with the observed obstacles and the components of `state`
  /// installed; nothing without an observed obstacle or when the budget runs out. See
  /// EdgeCostModel::installUnreachable.
  std::string installUnreachable(const Word* state) override;
  uint64_t computedEvaluations() const override { return evaluations(); }
  uint64_t reusedEvaluations() const override { return cacheHits(); }

  /// Adds an obstacle observed during execution to every world and drops the cache entries it
  /// may change: every feasible entry with a sampled (non-straight) drive, and every entry whose
  /// paths or installed component come near the obstacle. Impassable entries stay: one more
  /// obstacle never opens a way (so a re-plan after a box does not evaluate again every edge
  /// the first search found impassable). An obstacle equal to one already observed (the same
  /// box reported by a repair and then by the re-plan) is not added again and drops nothing.
  /// Returns how many edge and drive entries were dropped.
  std::size_t addObstacle(const ObstacleSpec& obstacle) override;
  /// Forgets every observed obstacle and clears the caches. Returns the dropped entries.
  std::size_t clearObstacles();
  std::vector<ObstacleSpec> observedObstacles() const;

  /// Cached edge evaluations.
  std::size_t cacheSize() const;
  /// Cached drives (retrieve and carrying drives are shared between edges).
  std::size_t driveCacheSize() const;
  /// evaluate() calls answered from the cache.
  uint64_t cacheHits() const;
  /// evaluate() calls that computed an evaluation.
  uint64_t evaluations() const;
  /// Median duration of the computed evaluations (ms; 0 before the first).
  double medianEvaluationMs() const;
  /// Drops every cached evaluation and drive (statistics stay).
  void clearCache();

  /// One line naming what every evaluation depends on: a hash of the goal (goalToYaml) and
  /// every option of the evaluator and its drive planner.
  std::string evaluationsFingerprint() const;
  /// Writes every cached edge evaluation and drive to `path` (whole or not at all), with
  /// evaluationsFingerprint(): `plan --evaluations-out`, so that a plan file can bring its
  /// search's evaluations to planner_node. INVALID_REQUEST when it cannot be written, or when
  /// obstacles were observed (the entries would not match a fresh evaluator's).
  Outcome saveEvaluations(const std::string& path) const;
  /// Adds the entries of a file written by saveEvaluations() to the caches. INVALID_REQUEST,
  /// naming the file and the problem (line number, or both fingerprints) and adding nothing,
  /// when it is not such a file, was made for another goal or other options, is truncated, or
  /// obstacles were observed already.
  Outcome loadEvaluations(const std::string& path);

  const MotionCostOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Loads the evaluations a plan file names (Plan::evaluations, relative to the folder of the
/// plan file `plan_path`) into `motion`. SUCCESS with an empty message when it names none;
/// INVALID_REQUEST when it names some and `motion` is null (another cost model) or they cannot
/// be loaded (see MotionEdgeEvaluator::loadEvaluations).
Outcome loadPlanEvaluations(const Plan& plan, const std::string& plan_path,
                            MotionEdgeEvaluator* motion);

/// The optimistic model of the lazy search over motion costs: MotionEdgeEvaluator::bound().
class MotionBoundCost : public EdgeCostModel
{
 public:
  explicit MotionBoundCost(MotionEdgeEvaluator& motion) : motion_(motion) {}
  EdgeCost evaluate(const EdgeQuery& query) override { return motion_.bound(query); }
  double lowerBound(int component) const override { return motion_.lowerBound(component); }
  std::string name() const override { return "motion_bound"; }

 private:
  MotionEdgeEvaluator& motion_;
};

/// A re-plan fallback evaluator (RecoveryPlanner::addReplanFallback) made from a motion
/// evaluator's options: the skid-steer lattice on, at most `states` per drive, past observed
/// obstacles only (DriveOptions::lattice_observed_only) unless `anywhere`, and then without the
/// drives tight against the structure (DriveOptions::tight_against_structure false); with its
/// optimistic model and its name in re-plan messages. planner_node's and the replan tool's
/// fallbacks.
struct LatticeFallback
{
  LatticeFallback(const AssemblyModel& model, const MotionCostOptions& base, uint64_t states,
                  bool anywhere);
  std::unique_ptr<MotionEdgeEvaluator> costs;
  std::unique_ptr<MotionBoundCost> bound;  ///< over `costs`
  std::string name;  ///< "with the skid-steer lattice past observed obstacles (N states)", ...
};

}  // namespace asm_planner
