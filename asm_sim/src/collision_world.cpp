/// @file collision_world.cpp
/// CollisionWorld over Bullet's btCollisionWorld (broadphase: dynamic AABB tree).
#include "asm_sim/collision_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <btBulletCollisionCommon.h>

namespace asm_sim
{
namespace
{
btTransform toBt(const BodyPose& p)
{
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(btScalar(p.x), btScalar(p.y), btScalar(p.z)));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(p.yaw)));
  return t;
}

struct Body
{
  std::string name;
  std::array<double, 3> size{{0, 0, 0}};
  BodyPose pose;
  int group = 0;
  std::unique_ptr<btBoxShape> shape;
  std::unique_ptr<btCollisionObject> object;
};

bool ignored(const std::vector<int>& ignore, int id)
{
  return std::find(ignore.begin(), ignore.end(), id) != ignore.end();
}

/// Collects penetrating bodies of a contact test.
struct OverlapCallback : btCollisionWorld::ContactResultCallback
{
  OverlapCallback(const btCollisionObject* probe, int mask, const std::vector<int>& ignore,
                  double tolerance)
      : probe_(probe), ignore_(ignore), tolerance_(tolerance)
  {
    m_collisionFilterGroup = GROUP_ALL;
    m_collisionFilterMask = mask;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override
  {
    if (!btCollisionWorld::ContactResultCallback::needsCollision(proxy))
      return false;
    const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    return !ignored(ignore_, obj->getUserIndex());
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override
  {
    if (cp.getDistance() < -tolerance_)
    {
      const btCollisionObject* other =
          a->getCollisionObject() == probe_ ? b->getCollisionObject() : a->getCollisionObject();
      hits.push_back(other->getUserIndex());
    }
    return 0;
  }
  const btCollisionObject* probe_;
  const std::vector<int>& ignore_;
  double tolerance_;
  std::vector<int> hits;
};

/// Closest ray hit that skips ignored bodies.
struct RayCallback : btCollisionWorld::ClosestRayResultCallback
{
  RayCallback(const btVector3& from, const btVector3& to, int mask, const std::vector<int>& ignore)
      : btCollisionWorld::ClosestRayResultCallback(from, to), ignore_(ignore)
  {
    m_collisionFilterGroup = GROUP_ALL;
    m_collisionFilterMask = mask;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override
  {
    if (!btCollisionWorld::ClosestRayResultCallback::needsCollision(proxy))
      return false;
    const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    return !ignored(ignore_, obj->getUserIndex());
  }
  const std::vector<int>& ignore_;
};
}  // namespace

struct CollisionWorld::Impl
{
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<Body>> bodies;
  int live = 0;

  Body& body(int id) const
  {
    if (id < 0 || id >= static_cast<int>(bodies.size()) || !bodies[id])
      throw std::out_of_range("CollisionWorld: no body " + std::to_string(id));
    return *bodies[id];
  }
};

CollisionWorld::CollisionWorld() : impl_(new Impl) {}

CollisionWorld::~CollisionWorld()
{
  for (auto& b : impl_->bodies)
    if (b)
      impl_->world.removeCollisionObject(b->object.get());
}

int CollisionWorld::addBox(const std::string& name, const std::array<double, 3>& size,
                           const BodyPose& pose, int group)
{
  auto body = std::make_unique<Body>();
  body->name = name;
  body->size = size;
  body->pose = pose;
  body->group = group;
  body->shape = std::make_unique<btBoxShape>(
      btVector3(btScalar(size[0] / 2), btScalar(size[1] / 2), btScalar(size[2] / 2)));
  body->shape->setMargin(btScalar(std::min(0.004, std::min({size[0], size[1], size[2]}) / 4)));
  body->object = std::make_unique<btCollisionObject>();
  body->object->setCollisionShape(body->shape.get());
  body->object->setWorldTransform(toBt(pose));
  const int id = static_cast<int>(impl_->bodies.size());
  body->object->setUserIndex(id);
  impl_->world.addCollisionObject(body->object.get(), group, GROUP_ALL);
  impl_->bodies.push_back(std::move(body));
  ++impl_->live;
  return id;
}

void CollisionWorld::remove(int id)
{
  Body& b = impl_->body(id);
  impl_->world.removeCollisionObject(b.object.get());
  impl_->bodies[id].reset();
  --impl_->live;
}

bool CollisionWorld::exists(int id) const
{
  return id >= 0 && id < static_cast<int>(impl_->bodies.size()) && impl_->bodies[id] != nullptr;
}

void CollisionWorld::setPose(int id, const BodyPose& pose)
{
  Body& b = impl_->body(id);
  b.pose = pose;
  b.object->setWorldTransform(toBt(pose));
  impl_->world.updateSingleAabb(b.object.get());
}

void CollisionWorld::setGroup(int id, int group)
{
  Body& b = impl_->body(id);
  if (b.group == group)
    return;
  b.group = group;
  impl_->world.removeCollisionObject(b.object.get());
  impl_->world.addCollisionObject(b.object.get(), group, GROUP_ALL);
}

BodyPose CollisionWorld::pose(int id) const
{
  return impl_->body(id).pose;
}
const std::array<double, 3>& CollisionWorld::size(int id) const
{
  return impl_->body(id).size;
}
const std::string& CollisionWorld::name(int id) const
{
  return impl_->body(id).name;
}
int CollisionWorld::group(int id) const
{
  return impl_->body(id).group;
}
int CollisionWorld::bodyCount() const
{
  return impl_->live;
}

std::vector<int> CollisionWorld::bodies() const
{
  std::vector<int> ids;
  for (size_t i = 0; i < impl_->bodies.size(); ++i)
    if (impl_->bodies[i])
      ids.push_back(static_cast<int>(i));
  return ids;
}

std::vector<int> CollisionWorld::overlaps(const std::array<double, 3>& size, const BodyPose& pose,
                                          int mask, const std::vector<int>& ignore,
                                          double tolerance) const
{
  btBoxShape shape(btVector3(btScalar(size[0] / 2), btScalar(size[1] / 2), btScalar(size[2] / 2)));
  shape.setMargin(btScalar(std::min(0.004, std::min({size[0], size[1], size[2]}) / 4)));
  btCollisionObject probe;
  probe.setCollisionShape(&shape);
  probe.setWorldTransform(toBt(pose));
  probe.setUserIndex(-1);
  OverlapCallback cb(&probe, mask, ignore, tolerance);
  impl_->world.contactTest(&probe, cb);
  std::sort(cb.hits.begin(), cb.hits.end());
  cb.hits.erase(std::unique(cb.hits.begin(), cb.hits.end()), cb.hits.end());
  return cb.hits;
}

int CollisionWorld::rayTest(const std::array<double, 3>& from, const std::array<double, 3>& to,
                            int mask, const std::vector<int>& ignore, double* fraction) const
{
  const btVector3 a(static_cast<btScalar>(from[0]), static_cast<btScalar>(from[1]),
                    static_cast<btScalar>(from[2]));
  const btVector3 b(static_cast<btScalar>(to[0]), static_cast<btScalar>(to[1]),
                    static_cast<btScalar>(to[2]));
  RayCallback cb(a, b, mask, ignore);
  impl_->world.rayTest(a, b, cb);
  if (!cb.hasHit())
    return -1;
  if (fraction)
    *fraction = cb.m_closestHitFraction;
  return cb.m_collisionObject->getUserIndex();
}

}  // namespace asm_sim
