#include "world/obstacle_probe.hpp"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>

#include "world/bullet_obstacles.hpp"

namespace skyherd {

struct BulletObstacleProbe::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  world_detail::BulletObstacles obstacles;
  btSphereShape probe_shape;
  btCollisionObject probe;

  explicit Impl(double r) : probe_shape(r) {}
  ~Impl() {
    world.removeCollisionObject(&probe);
    world_detail::remove_obstacle_objects(&world, &obstacles);
  }
};

BulletObstacleProbe::BulletObstacleProbe(const ObstacleSet& set, double probe_radius_m)
    : impl_(std::make_unique<Impl>(probe_radius_m)) {
  world_detail::add_obstacle_objects(&impl_->world, set, &impl_->obstacles);
  btCollisionObject& p = impl_->probe;
  p.setCollisionShape(&impl_->probe_shape);
  p.getWorldTransform().setIdentity();
  p.setUserIndex(0);  // an agent
  p.forceActivationState(DISABLE_DEACTIVATION);
  p.setCollisionFlags(p.getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
  impl_->world.addCollisionObject(&p, btBroadphaseProxy::DefaultFilter,
                                  btBroadphaseProxy::AllFilter);
}

BulletObstacleProbe::~BulletObstacleProbe() = default;

double BulletObstacleProbe::gjk_distance(int k, const Vec3& p_m, double radius_m,
                                         Vec3* normal_out) const {
  const btCollisionObject& o = *impl_->obstacles.objects.at(k);
  btSphereShape sphere(radius_m);
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&sphere, static_cast<const btConvexShape*>(o.getCollisionShape()),
                        &simplex, &epa);
  btGjkPairDetector::ClosestPointInput in;
  in.m_transformA.setIdentity();
  in.m_transformA.setOrigin(btVector3(p_m.x(), p_m.y(), p_m.z()));
  in.m_transformB = o.getWorldTransform();
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  if (normal_out) {
    const btVector3& n = out.m_normalOnBInWorld;
    *normal_out = Vec3(n.x(), n.y(), n.z());
  }
  return out.m_distance;
}

std::vector<ProbeContact> BulletObstacleProbe::contacts(const Vec3& p_m) {
  impl_->probe.getWorldTransform().setOrigin(btVector3(p_m.x(), p_m.y(), p_m.z()));
  btCollisionDispatcher& d = impl_->dispatcher;
  for (int k = 0; k < d.getNumManifolds(); ++k) d.getManifoldByIndexInternal(k)->clearManifold();
  impl_->world.performDiscreteCollisionDetection();
  std::vector<ProbeContact> out;
  for (int k = 0; k < d.getNumManifolds(); ++k) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(k);
    if (m->getNumContacts() == 0) continue;
    double depth = -m->getContactPoint(0).getDistance();
    for (int j = 1; j < m->getNumContacts(); ++j)
      depth = std::max(depth, double(-m->getContactPoint(j).getDistance()));
    if (!(depth > 0)) continue;
    const int u0 = m->getBody0()->getUserIndex(), u1 = m->getBody1()->getUserIndex();
    out.push_back({obstacle_from_user_index(u0 == 0 ? u1 : u0), depth});
  }
  std::sort(out.begin(), out.end(),
            [](const ProbeContact& a, const ProbeContact& b) { return a.obstacle < b.obstacle; });
  return out;
}

}  // namespace skyherd
