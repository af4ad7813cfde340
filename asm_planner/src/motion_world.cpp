#include "asm_planner/motion_world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace asm_planner
{
namespace
{
using Object = fcl::CollisionObjectd;

constexpr double MIN_EXTENT = 0.01;  // no degenerate FCL boxes

fcl::Transform3d transformOf(const WorldBox& b)
{
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = fcl::Vector3d(b.x, b.y, 0.5 * b.height);
  return t;
}

std::shared_ptr<fcl::Boxd> shapeOf(const WorldBox& b, double shrink = 0.0)
{
  return std::make_shared<fcl::Boxd>(std::max(MIN_EXTENT, b.length - 2.0 * shrink),
                                     std::max(MIN_EXTENT, b.width - 2.0 * shrink),
                                     std::max(MIN_EXTENT, b.height));
}

/// A query object (FCL leaves the user data uninitialised).
std::unique_ptr<Object> queryObject(const std::shared_ptr<fcl::Boxd>& shape)
{
  auto o = std::make_unique<Object>(shape);
  o->setUserData(nullptr);
  return o;
}

void place(Object& o, const WorldBox& b)
{
  o.setTransform(transformOf(b));
  o.computeAABB();
}

/// World objects carry index + 1 as user data; query objects carry none (-1).
int indexOf(const Object* o)
{
  return static_cast<int>(reinterpret_cast<intptr_t>(o->getUserData())) - 1;
}

struct CollideData
{
  const char* active;
  bool first_only;
  int best = -1;  // lowest colliding index so far
};

bool collideCallback(Object* a, Object* b, void* cdata)
{
  auto* d = static_cast<CollideData*>(cdata);
  const int i = std::max(indexOf(a), indexOf(b));
  if (i < 0 || !d->active[i] || (d->best >= 0 && i >= d->best))
    return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  if (fcl::collide(a, b, request, result) == 0)
    return false;
  d->best = i;
  return d->first_only;
}

struct DistanceData
{
  const char* active;
  double min;
};

bool distanceCallback(Object* a, Object* b, void* cdata, double& dist)
{
  auto* d = static_cast<DistanceData*>(cdata);
  const int i = std::max(indexOf(a), indexOf(b));
  if (i >= 0 && d->active[i])
  {
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    d->min = std::min(d->min, std::max(0.0, fcl::distance(a, b, request, result)));
  }
  dist = d->min;
  return d->min <= 0.0;
}

/// Lowest-index object among `active` colliding with `query`, or -1; any one when `first_only`.
int collide(const fcl::DynamicAABBTreeCollisionManagerd& manager, Object& query, const char* active,
            bool first_only)
{
  CollideData data{active, first_only};
  manager.collide(&query, &data, collideCallback);
  return data.best;
}

double topOf(const Component& c)
{
  return std::max(MIN_EXTENT, c.center[2] + 0.5 * c.size[2]);
}

}  // namespace

struct MotionWorld::Impl
{
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<std::unique_ptr<Object>> objects;  // parallel to MotionWorld::objects_
  std::unique_ptr<Object> robot;
  std::shared_ptr<fcl::Boxd> probe_shape;  // the robot box grown by a clearance cap
  std::unique_ptr<Object> probe;
  std::vector<std::unique_ptr<Object>> carried;  // per component, shrunk by CARRY_MARGIN
  std::unique_ptr<Object> robot_wide;            // robot and carried grown by DRIVE_MARGIN
  std::vector<std::unique_ptr<Object>> carried_wide;
  std::unique_ptr<Object> robot_near;  // grown by the fixed clearance (setFixedClearance)
  std::vector<std::unique_ptr<Object>> carried_near;
  std::vector<char> registered;  // per object: in `manager`
};

MotionWorld::MotionWorld(const AssemblyModel& model) : model_(model), impl_(new Impl)
{
  const GoalSpec& goal = model.goal();
  const EnvironmentSpec& env = goal.environment;
  const Rect& r = env.bounds;
  const double t = std::max(MIN_EXTENT, env.wall_thickness);
  const double h = std::max(MIN_EXTENT, env.wall_height);
  const double w = r.max[0] - r.min[0];
  const double d = r.max[1] - r.min[1];
  const double cx = 0.5 * (r.min[0] + r.max[0]);
  const double cy = 0.5 * (r.min[1] + r.max[1]);
  addObject(
      {WorldObjectKind::WALL, -1, "wall west", {r.min[0] - 0.5 * t, cy, 0.0, t, d + 2 * t, h}});
  addObject(
      {WorldObjectKind::WALL, -1, "wall east", {r.max[0] + 0.5 * t, cy, 0.0, t, d + 2 * t, h}});
  addObject(
      {WorldObjectKind::WALL, -1, "wall south", {cx, r.min[1] - 0.5 * t, 0.0, w + 2 * t, t, h}});
  addObject(
      {WorldObjectKind::WALL, -1, "wall north", {cx, r.max[1] + 0.5 * t, 0.0, w + 2 * t, t, h}});
  for (const ObstacleSpec& o : env.obstacles)
    addObject({WorldObjectKind::OBSTACLE,
               -1,
               "obstacle " + o.id,
               {o.center[0], o.center[1], o.yaw, o.size[0], o.size[1], o.height}});
  for (const Component& c : model.components())
    addObject({WorldObjectKind::STORED,
               c.index,
               "stored component " + c.id,
               {c.storage.x, c.storage.y, c.storage.yaw, c.size[0], c.size[1], c.size[2]}});
  for (const Component& c : model.components())
    addObject({WorldObjectKind::INSTALLED, c.index, "structure component " + c.id,
               installedBox(c.index)});

  const ManipulatorSpec& m = goal.manipulator;
  const WorldBox robot{0.0, 0.0, 0.0, m.footprint[0], m.footprint[1], ROBOT_HEIGHT};
  impl_->robot = queryObject(shapeOf(robot));
  impl_->robot_wide = queryObject(shapeOf(robot, -DRIVE_MARGIN));
  impl_->probe_shape = shapeOf(robot);
  impl_->probe = queryObject(impl_->probe_shape);
  for (const Component& c : model.components())
  {
    const WorldBox b{0.0, 0.0, 0.0, c.size[0], c.size[1], topOf(c)};
    impl_->carried.push_back(queryObject(shapeOf(b, CARRY_MARGIN)));
    impl_->carried_wide.push_back(queryObject(shapeOf(b, -DRIVE_MARGIN)));
  }
  setScene(WorldScene{});
}

MotionWorld::~MotionWorld() = default;

void MotionWorld::addObject(const WorldObject& object)
{
  objects_.push_back(object);
  auto o = std::make_unique<Object>(shapeOf(object.box), transformOf(object.box));
  o->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(objects_.size())));
  o->computeAABB();
  impl_->objects.push_back(std::move(o));
  impl_->registered.push_back(0);
  active_.push_back(1);
  carried_active_.push_back(1);
  fixed_.push_back(object.kind == WorldObjectKind::WALL ||
                   object.kind == WorldObjectKind::OBSTACLE ||
                   object.kind == WorldObjectKind::OBSERVED);
}

int MotionWorld::addObstacle(const ObstacleSpec& o)
{
  addObject({WorldObjectKind::OBSERVED,
             -1,
             "observed obstacle " + o.id,
             {o.center[0], o.center[1], o.yaw, o.size[0], o.size[1], o.height}});
  syncManager();
  return static_cast<int>(objects_.size()) - 1;
}

void MotionWorld::setScene(const WorldScene& scene)
{
  scene_ = scene;
  const std::vector<int> none;
  const std::vector<int>& touching =
      scene.carried.component >= 0 ? model_.neighbours(scene.carried.component) : none;
  for (std::size_t i = 0; i < objects_.size(); ++i)
  {
    const WorldObject& o = objects_[i];
    const bool installed =
        o.component >= 0 && scene.installed && testBit(scene.installed, o.component);
    switch (o.kind)
    {
      case WorldObjectKind::STORED:
        active_[i] = scene.stored && !installed && o.component != scene.handled &&
                     !(scene.left_slot && (*scene.left_slot)[o.component]);
        break;
      case WorldObjectKind::INSTALLED:
        active_[i] = installed && o.component != scene.handled;
        break;
      default:
        active_[i] = 1;
    }
    // The carried component may touch the components it is installed against.
    carried_active_[i] =
        active_[i] && !(o.kind == WorldObjectKind::INSTALLED &&
                        std::binary_search(touching.begin(), touching.end(), o.component));
  }
  syncManager();
}

void MotionWorld::syncManager()
{
  // The manager holds exactly the counted objects: inactive ones would cost tree traversal.
  if (impl_->registered == active_)
    return;
  std::vector<Object*> objects;
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (active_[i])
      objects.push_back(impl_->objects[i].get());
  impl_->manager.clear();
  impl_->manager.registerObjects(objects);
  impl_->manager.setup();
  impl_->registered = active_;
}

WorldBox MotionWorld::robotBox(const Pose2D& pose) const
{
  const ManipulatorSpec& m = model_.goal().manipulator;
  return {pose.x, pose.y, pose.yaw, m.footprint[0], m.footprint[1], ROBOT_HEIGHT};
}

WorldBox MotionWorld::carriedBox(const Pose2D& pose, const CarriedComponent& carried) const
{
  const Component& c = model_.component(carried.component);
  const double s = model_.goal().manipulator.approach_standoff;
  return {pose.x + s * std::cos(pose.yaw),
          pose.y + s * std::sin(pose.yaw),
          pose.yaw + carried.yaw,
          c.size[0],
          c.size[1],
          topOf(c)};
}

WorldBox MotionWorld::installedBox(int component) const
{
  const Component& c = model_.component(component);
  return {c.center[0], c.center[1], c.yaw, c.size[0], c.size[1], topOf(c)};
}

void MotionWorld::setFixedClearance(double clearance)
{
  clearance = std::max(0.0, clearance);
  if (clearance == fixed_clearance_)
    return;
  fixed_clearance_ = clearance;
  impl_->robot_near.reset();
  impl_->carried_near.clear();
  if (clearance <= 0.0)
    return;
  const ManipulatorSpec& m = model_.goal().manipulator;
  const WorldBox robot{0.0, 0.0, 0.0, m.footprint[0], m.footprint[1], ROBOT_HEIGHT};
  impl_->robot_near = queryObject(shapeOf(robot, -clearance));
  for (const Component& c : model_.components())
  {
    const WorldBox b{0.0, 0.0, 0.0, c.size[0], c.size[1], topOf(c)};
    impl_->carried_near.push_back(queryObject(shapeOf(b, -clearance)));
  }
}

int MotionWorld::robotHit(const Pose2D& pose, bool carried, bool first_only) const
{
  const char* counted = carried ? carried_active_.data() : active_.data();
  const bool near = !wide_ && fixed_clearance_ > 0.0;
  if (!(wide_ && wide_fixed_only_) && !near)
    return robotHitWith(pose, carried, wide_ ? Shape::WIDE : Shape::EXACT, counted, first_only);
  // Keeping the margin from walls and obstacles only, the rest keeps the fixed clearance.
  const Shape inner = wide_ && fixed_clearance_ > 0.0 ? Shape::NEAR : Shape::EXACT;
  const int exact = robotHitWith(pose, carried, inner, counted, first_only);
  if (exact >= 0 && first_only)
    return exact;
  // Walls and obstacles are always counted, so fixed_ needs no intersection with `counted`.
  const int margin =
      robotHitWith(pose, carried, near ? Shape::NEAR : Shape::WIDE, fixed_.data(), first_only);
  if (exact < 0 || margin < 0)
    return std::max(exact, margin);
  return std::min(exact, margin);
}

int MotionWorld::robotHitWith(const Pose2D& pose, bool carried, Shape shape, const char* mask,
                              bool first_only) const
{
  if (!carried)
  {
    Object& r = shape == Shape::WIDE   ? *impl_->robot_wide
                : shape == Shape::NEAR ? *impl_->robot_near
                                       : *impl_->robot;
    place(r, robotBox(pose));
    return collide(impl_->manager, r, mask, first_only);
  }
  const int c = scene_.carried.component;
  Object& o = shape == Shape::WIDE   ? *impl_->carried_wide[c]
              : shape == Shape::NEAR ? *impl_->carried_near[c]
                                     : *impl_->carried[c];
  place(o, carriedBox(pose, scene_.carried));
  return collide(impl_->manager, o, mask, first_only);
}

bool MotionWorld::robotFree(const Pose2D& pose) const
{
  if (robotHit(pose, false, true) >= 0)
    return false;
  return scene_.carried.component < 0 || robotHit(pose, true, true) < 0;
}

int MotionWorld::robotCollision(const Pose2D& pose, bool* by_carried) const
{
  const int base = robotHit(pose, false, false);
  const int carried = scene_.carried.component >= 0 ? robotHit(pose, true, false) : -1;
  if (by_carried)
    *by_carried = base < 0 && carried >= 0;
  if (base < 0)
    return carried;
  return carried < 0 ? base : std::min(base, carried);
}

int MotionWorld::boxCollision(const WorldBox& box, bool with_structure) const
{
  Object o(shapeOf(box), transformOf(box));
  o.setUserData(nullptr);
  o.computeAABB();
  if (with_structure)
    return collide(impl_->manager, o, active_.data(), false);
  std::vector<char> environment = active_;
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].kind == WorldObjectKind::INSTALLED)
      environment[i] = 0;
  return collide(impl_->manager, o, environment.data(), false);
}

double MotionWorld::clearance(const Pose2D& pose, double cap) const
{
  if (cap <= 0.0)
    return 0.0;
  // The grown box contains every point within `cap` of the robot: free means clearance >= cap.
  const WorldBox robot = robotBox(pose);
  impl_->probe_shape->side =
      fcl::Vector3d(robot.length + 2.0 * cap, robot.width + 2.0 * cap, robot.height);
  impl_->probe_shape->computeLocalAABB();
  place(*impl_->probe, robot);
  if (collide(impl_->manager, *impl_->probe, active_.data(), true) < 0)
    return cap;
  place(*impl_->robot, robot);
  DistanceData data{active_.data(), cap};
  impl_->manager.distance(impl_->robot.get(), &data, distanceCallback);
  return std::min(cap, data.min);
}

double MotionWorld::footprintRadius() const
{
  const ManipulatorSpec& m = model_.goal().manipulator;
  double r = 0.5 * std::hypot(m.footprint[0], m.footprint[1]);
  if (scene_.carried.component < 0)
    return r;
  const WorldBox b = carriedBox(Pose2D{}, scene_.carried);
  const double c = std::cos(b.yaw);
  const double s = std::sin(b.yaw);
  for (double u : {-0.5, 0.5})
    for (double v : {-0.5, 0.5})
      r = std::max(r, std::hypot(b.x + c * u * b.length - s * v * b.width,
                                 b.y + s * u * b.length + c * v * b.width));
  return r;
}

double MotionWorld::maxFootprintRadius() const
{
  const ManipulatorSpec& m = model_.goal().manipulator;
  double r = 0.5 * std::hypot(m.footprint[0], m.footprint[1]);
  for (const Component& c : model_.components())
    r = std::max(r, m.approach_standoff + 0.5 * std::hypot(c.size[0], c.size[1]));
  return r;
}

double MotionWorld::carriedYaw(const AssemblyModel& model, int component, int approach)
{
  const Component& c = model.component(component);
  return std::remainder(c.yaw - c.approaches[approach].yaw, 2.0 * M_PI);
}

}  // namespace asm_planner
