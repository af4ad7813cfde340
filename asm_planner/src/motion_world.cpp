#include "asm_planner/motion_world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace asm_planner
{
namespace
{
using Object = fcl::CollisionObjectd;

constexpr double MIN_EXTENT = 0.01;  // no degenerate FCL boxes

/// cos and sin of the last yaw asked for: a pose check places the base and the carried
/// component (twice each with two query shapes) at the same few yaws.
struct Trig
{
  double yaw = std::numeric_limits<double>::quiet_NaN();
  double c = 1.0;
  double s = 0.0;

  void of(double angle)
  {
    if (angle == yaw)
      return;
    yaw = angle;
    c = std::cos(angle);
    s = std::sin(angle);
  }
};

/// The box's pose, rotated by the yaw whose cosine and sine are c and s. The rotation is
/// computed term by term as Eigen::AngleAxisd(yaw, UnitZ()).toRotationMatrix() computes it, so
/// that every collision answer is bit for bit what it was with it.
fcl::Transform3d transformOf(const WorldBox& b, double c, double s)
{
  const double sx = s * 0.0, sy = s * 0.0, sz = s * 1.0;
  const double c1x = (1.0 - c) * 0.0, c1y = (1.0 - c) * 0.0, c1z = (1.0 - c) * 1.0;
  fcl::Transform3d t = fcl::Transform3d::Identity();
  Eigen::Matrix3d r;
  r(0, 1) = c1x * 0.0 - sz;
  r(1, 0) = c1x * 0.0 + sz;
  r(0, 2) = c1x * 1.0 + sy;
  r(2, 0) = c1x * 1.0 - sy;
  r(1, 2) = c1y * 1.0 - sx;
  r(2, 1) = c1y * 1.0 + sx;
  r(0, 0) = c1x * 0.0 + c;
  r(1, 1) = c1y * 0.0 + c;
  r(2, 2) = c1z * 1.0 + c;
  t.linear() = r;
  t.translation() = fcl::Vector3d(b.x, b.y, 0.5 * b.height);
  return t;
}

fcl::Transform3d transformOf(const WorldBox& b)
{
  return transformOf(b, std::cos(b.yaw), std::sin(b.yaw));
}

std::shared_ptr<fcl::Boxd> shapeOf(const WorldBox& b, double shrink = 0.0)
{
  return std::make_shared<fcl::Boxd>(std::max(MIN_EXTENT, b.length - 2.0 * shrink),
                                     std::max(MIN_EXTENT, b.width - 2.0 * shrink),
                                     std::max(MIN_EXTENT, b.height));
}

/// A query object, placed before each query.
std::unique_ptr<Object> queryObject(const std::shared_ptr<fcl::Boxd>& shape)
{
  return std::make_unique<Object>(shape);
}

/// A robot query shape, grown on demand by MotionWorld::inflation() (its box is resized only
/// when the inflation asked for changes).
class QueryBox
{
 public:
  explicit QueryBox(const std::shared_ptr<fcl::Boxd>& shape)
      : object_(queryObject(shape)),
        box_(shape.get()),
        length_(shape->side[0]),
        width_(shape->side[1])
  {
  }

  /// The query object with its box grown by `inflation` on each side in the plane.
  Object& at(double inflation)
  {
    if (inflation != grown_)
    {
      box_->side[0] = std::max(MIN_EXTENT, length_ + 2.0 * inflation);
      box_->side[1] = std::max(MIN_EXTENT, width_ + 2.0 * inflation);
      box_->computeLocalAABB();
      grown_ = inflation;
    }
    return *object_;
  }

 private:
  std::unique_ptr<Object> object_;
  fcl::Boxd* box_;
  double length_, width_;  // at zero inflation
  double grown_ = 0.0;
};

// A query object's FCL AABB is never read (flatBoxOf() replaces it), so it is not computed.
void place(Object& o, const WorldBox& b)
{
  o.setTransform(transformOf(b));
}

void place(Object& o, const WorldBox& b, Trig& trig)
{
  trig.of(b.yaw);
  o.setTransform(transformOf(b, trig.c, trig.s));
}

/// An object's AABB in the plane (every box spans z from the floor up, so z always overlaps).
struct FlatBox
{
  double min_x, min_y, max_x, max_y;
};

/// The tight planar AABB of a box object, grown by a micrometre. (FCL's own AABB of a rotated
/// object is the cube round its bounding sphere: for a carried beam several times the area, and
/// as many more narrow-phase calls. Growing it keeps every pair the narrow phase could call
/// touching.)
FlatBox flatBoxOf(const Object& o)
{
  constexpr double GROW = 1e-6;
  const fcl::Vector3d& side = static_cast<const fcl::Boxd*>(o.collisionGeometry().get())->side;
  const fcl::Transform3d& t = o.getTransform();
  const fcl::Matrix3d& r = t.linear();
  const fcl::Vector3d& c = t.translation();
  double e[2];
  for (int i = 0; i < 2; ++i)
    e[i] = 0.5 * (std::fabs(r(i, 0)) * side[0] + std::fabs(r(i, 1)) * side[1] +
                  std::fabs(r(i, 2)) * side[2]) +
           GROW;
  return {c[0] - e[0], c[1] - e[1], c[0] + e[0], c[1] + e[1]};
}

/// Distance between two planar AABBs (0 when they overlap).
double flatDistance(const FlatBox& a, const FlatBox& b)
{
  const double dx = std::max({0.0, a.min_x - b.max_x, b.min_x - a.max_x});
  const double dy = std::max({0.0, a.min_y - b.max_y, b.min_y - a.max_y});
  return std::hypot(dx, dy);
}

/// The counted objects, for collision queries: their planar AABBs, and a grid of 1 m cells
/// over the room whose every cell has a bitset of the objects overlapping it (positions in
/// `counted`, so that a query meets its candidates in ascending index order). With a few dozen
/// boxes this is several times cheaper than FCL's dynamic AABB tree; the narrow phase is asked
/// the same pairs, in the tree's argument order (world object first).
struct Broadphase
{
  static constexpr double CELL = 1.0;  // m

  std::vector<int> counted;    // indices of the counted objects, ascending
  std::vector<FlatBox> boxes;  // their AABBs, parallel to `counted`
  double min_x = 0.0, min_y = 0.0;
  int nx = 1, ny = 1;
  std::size_t words = 1;
  std::vector<uint64_t> grid;          // nx * ny cells of `words` words
  mutable std::vector<uint64_t> bits;  // a query's candidates

  void setRoom(const Rect& room)
  {
    min_x = room.min[0];
    min_y = room.min[1];
    nx = std::max(1, static_cast<int>(std::ceil((room.max[0] - room.min[0]) / CELL)));
    ny = std::max(1, static_cast<int>(std::ceil((room.max[1] - room.min[1]) / CELL)));
  }

  /// The cells a box overlaps; cells beyond the room are clamped to its edge cells (a box
  /// beyond an edge and a query beyond it meet there).
  void cells(const FlatBox& b, int& x0, int& x1, int& y0, int& y1) const
  {
    auto cx = [&](double x)
    { return std::clamp(static_cast<int>(std::floor((x - min_x) / CELL)), 0, nx - 1); };
    auto cy = [&](double y)
    { return std::clamp(static_cast<int>(std::floor((y - min_y) / CELL)), 0, ny - 1); };
    x0 = cx(b.min_x);
    x1 = cx(b.max_x);
    y0 = cy(b.min_y);
    y1 = cy(b.max_y);
  }

  void build(const std::vector<std::unique_ptr<Object>>& objects, const std::vector<char>& active)
  {
    counted.clear();
    boxes.clear();
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (active[i])
      {
        counted.push_back(static_cast<int>(i));
        boxes.push_back(flatBoxOf(*objects[i]));
      }
    words = std::max<std::size_t>(1, (counted.size() + 63) / 64);
    grid.assign(static_cast<std::size_t>(nx) * ny * words, 0);
    bits.assign(words, 0);
    for (std::size_t k = 0; k < counted.size(); ++k)
    {
      int x0, x1, y0, y1;
      cells(boxes[k], x0, x1, y0, y1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
          grid[(static_cast<std::size_t>(y) * nx + x) * words + k / 64] |= uint64_t{1} << (k % 64);
    }
  }

  /// Lowest-index object among `active` colliding with `query`, or -1.
  int collide(const std::vector<std::unique_ptr<Object>>& objects, Object& query,
              const char* active) const
  {
    const FlatBox q = flatBoxOf(query);
    int x0, x1, y0, y1;
    cells(q, x0, x1, y0, y1);
    std::fill(bits.begin(), bits.end(), 0);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
      {
        const uint64_t* cell = &grid[(static_cast<std::size_t>(y) * nx + x) * words];
        for (std::size_t w = 0; w < words; ++w)
          bits[w] |= cell[w];
      }
    for (std::size_t w = 0; w < words; ++w)
      for (uint64_t m = bits[w]; m != 0; m &= m - 1)
      {
        const std::size_t k = w * 64 + static_cast<std::size_t>(__builtin_ctzll(m));
        const FlatBox& b = boxes[k];
        if (b.min_x > q.max_x || b.min_y > q.max_y || b.max_x < q.min_x || b.max_y < q.min_y)
          continue;
        const int i = counted[k];
        if (!active[i])
          continue;
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        if (fcl::collide(objects[i].get(), &query, request, result) != 0)
          return i;
      }
    return -1;
  }
};

double topOf(const Component& c)
{
  return std::max(MIN_EXTENT, c.center[2] + 0.5 * c.size[2]);
}

/// MotionWorld::carriedBox() for a base whose yaw has cosine c and sine s.
WorldBox carriedBoxAt(const AssemblyModel& model, const Pose2D& pose,
                      const CarriedComponent& carried, double c, double s)
{
  const Component& comp = model.component(carried.component);
  const double standoff = model.goal().manipulator.approach_standoff;
  return {pose.x + standoff * c, pose.y + standoff * s, pose.yaw + carried.yaw,
          comp.size[0],          comp.size[1],          topOf(comp)};
}

}  // namespace

struct MotionWorld::Impl
{
  Broadphase broadphase;                         // the counted objects
  Trig robot_trig;                               // the base's yaw
  Trig carried_trig;                             // the carried component's yaw
  std::vector<std::unique_ptr<Object>> objects;  // parallel to MotionWorld::objects_
  std::unique_ptr<QueryBox> robot;
  std::shared_ptr<fcl::Boxd> probe_shape;  // the robot box grown by a clearance cap
  std::unique_ptr<Object> probe;
  std::vector<QueryBox> carried;         // per component, shrunk by CARRY_MARGIN
  std::unique_ptr<QueryBox> robot_wide;  // robot and carried grown by DRIVE_MARGIN
  std::vector<QueryBox> carried_wide;
  std::unique_ptr<QueryBox> robot_near;  // grown by the fixed clearance (setFixedClearance)
  std::vector<QueryBox> carried_near;
  std::vector<char> registered;   // per object: in `counted`
  double footprint_radius = 0.0;  // footprintRadius() of the scene
};

MotionWorld::MotionWorld(const AssemblyModel& model) : model_(model), impl_(new Impl)
{
  const GoalSpec& goal = model.goal();
  const EnvironmentSpec& env = goal.environment;
  const Rect& r = env.bounds;
  impl_->broadphase.setRoom(r);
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
  impl_->robot = std::make_unique<QueryBox>(shapeOf(robot));
  impl_->robot_wide = std::make_unique<QueryBox>(shapeOf(robot, -DRIVE_MARGIN));
  impl_->probe_shape = shapeOf(robot);
  impl_->probe = queryObject(impl_->probe_shape);
  for (const Component& c : model.components())
  {
    const WorldBox b{0.0, 0.0, 0.0, c.size[0], c.size[1], topOf(c)};
    impl_->carried.emplace_back(shapeOf(b, CARRY_MARGIN));
    impl_->carried_wide.emplace_back(shapeOf(b, -DRIVE_MARGIN));
  }
  setScene(WorldScene{});
}

MotionWorld::~MotionWorld() = default;

void MotionWorld::addObject(const WorldObject& object)
{
  objects_.push_back(object);
  impl_->objects.push_back(std::make_unique<Object>(shapeOf(object.box), transformOf(object.box)));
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
  syncBroadphase();
  return static_cast<int>(objects_.size()) - 1;
}

void MotionWorld::moveStructure(const StructureOffset& offset)
{
  for (std::size_t i = 0; i < objects_.size(); ++i)
  {
    WorldObject& o = objects_[i];
    if (o.kind != WorldObjectKind::INSTALLED)
      continue;
    o.box = installedBox(o.component);
    o.box.x += offset.dx;
    o.box.y += offset.dy;
    impl_->objects[i]->setTransform(transformOf(o.box));
    impl_->objects[i]->computeAABB();
  }
  structure_ = offset;
  impl_->registered.clear();  // the broad phase holds the old boxes: rebuilt by syncBroadphase()
}

void MotionWorld::setScene(const WorldScene& scene)
{
  scene_ = scene;
  if (scene.structure != structure_)
    moveStructure(scene.structure);
  const std::vector<int> none;
  const std::vector<int>& touching =
      scene.carried.component >= 0 ? model_.neighbours(scene.carried.component) : none;
  const double lift = model_.goal().manipulator.carry_height;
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
    // The carried component may touch the components it is installed against, and passes
    // over what is no higher than its underside (every box stands on the floor).
    carried_active_[i] = active_[i] && o.box.height > lift &&
                         !(o.kind == WorldObjectKind::INSTALLED &&
                           std::binary_search(touching.begin(), touching.end(), o.component));
  }
  impl_->footprint_radius = computeFootprintRadius();
  syncBroadphase();
}

void MotionWorld::syncBroadphase()
{
  // The broad phase holds exactly the counted objects: inactive ones would cost a scan.
  if (impl_->registered == active_)
    return;
  impl_->broadphase.build(impl_->objects, active_);
  impl_->registered = active_;
}

WorldBox MotionWorld::robotBox(const Pose2D& pose) const
{
  const ManipulatorSpec& m = model_.goal().manipulator;
  return {pose.x, pose.y, pose.yaw, m.footprint[0], m.footprint[1], ROBOT_HEIGHT};
}

WorldBox MotionWorld::carriedBox(const Pose2D& pose, const CarriedComponent& carried) const
{
  return carriedBoxAt(model_, pose, carried, std::cos(pose.yaw), std::sin(pose.yaw));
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
  impl_->robot_near = std::make_unique<QueryBox>(shapeOf(robot, -clearance));
  for (const Component& c : model_.components())
  {
    const WorldBox b{0.0, 0.0, 0.0, c.size[0], c.size[1], topOf(c)};
    impl_->carried_near.emplace_back(shapeOf(b, -clearance));
  }
}

int MotionWorld::robotHit(const Pose2D& pose, bool carried, bool first_only) const
{
  const char* counted = carried ? carried_active_.data() : active_.data();
  const bool near = !wide_ && fixed_clearance_ > 0.0;
  if (!(wide_ && wide_fixed_only_) && !near)
    return robotHitWith(pose, carried, wide_ ? Shape::WIDE : Shape::EXACT, counted);
  // Keeping the margin from walls and obstacles only, the rest keeps the fixed clearance.
  const Shape inner = wide_ && fixed_clearance_ > 0.0 ? Shape::NEAR : Shape::EXACT;
  const int exact = robotHitWith(pose, carried, inner, counted);
  if (exact >= 0 && first_only)
    return exact;
  // Walls and obstacles are always counted, so fixed_ needs no intersection with `counted`.
  const int margin = robotHitWith(pose, carried, near ? Shape::NEAR : Shape::WIDE, fixed_.data());
  if (exact < 0 || margin < 0)
    return std::max(exact, margin);
  return std::min(exact, margin);
}

int MotionWorld::robotHitWith(const Pose2D& pose, bool carried, Shape shape, const char* mask) const
{
  if (!carried)
  {
    QueryBox& q = shape == Shape::WIDE   ? *impl_->robot_wide
                  : shape == Shape::NEAR ? *impl_->robot_near
                                         : *impl_->robot;
    Object& r = q.at(inflation_);
    place(r, robotBox(pose), impl_->robot_trig);
    return impl_->broadphase.collide(impl_->objects, r, mask);
  }
  const int c = scene_.carried.component;
  QueryBox& q = shape == Shape::WIDE   ? impl_->carried_wide[c]
                : shape == Shape::NEAR ? impl_->carried_near[c]
                                       : impl_->carried[c];
  Object& o = q.at(inflation_);
  impl_->robot_trig.of(pose.yaw);
  place(o, carriedBoxAt(model_, pose, scene_.carried, impl_->robot_trig.c, impl_->robot_trig.s),
        impl_->carried_trig);
  return impl_->broadphase.collide(impl_->objects, o, mask);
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
  if (with_structure)
    return impl_->broadphase.collide(impl_->objects, o, active_.data());
  std::vector<char> environment = active_;
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].kind == WorldObjectKind::INSTALLED)
      environment[i] = 0;
  return impl_->broadphase.collide(impl_->objects, o, environment.data());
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
  if (impl_->broadphase.collide(impl_->objects, *impl_->probe, active_.data()) < 0)
    return cap;
  Object& base = impl_->robot->at(0.0);
  place(base, robot);
  const FlatBox box = flatBoxOf(base);
  double best = cap;
  const Broadphase& bp = impl_->broadphase;
  for (std::size_t k = 0; k < bp.counted.size(); ++k)
  {
    Object& o = *impl_->objects[bp.counted[k]];
    // Boxes whose AABBs are this far apart are no nearer.
    if (flatDistance(bp.boxes[k], box) >= best)
      continue;
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    best = std::min(best, std::max(0.0, fcl::distance(&o, &base, request, result)));
    if (best <= 0.0)
      break;
  }
  return std::min(cap, best);
}

double MotionWorld::footprintRadius() const
{
  return impl_->footprint_radius;
}

double MotionWorld::computeFootprintRadius() const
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
