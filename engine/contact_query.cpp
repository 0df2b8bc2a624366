#include "engine/contact_query.hpp"

// Bullet's double-precision build, private to engine/ (see physics_world.cpp).
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

static_assert(sizeof(btScalar) == sizeof(double),
              "engine/ must be built against bullet-float64 (BT_USE_DOUBLE_PRECISION)");

namespace skyherd {
namespace {

// The same ground as PhysicsWorld's (physics_world.cpp explains both
// overrides): the plane z = 0 whose AABB ends at z = 0, so only agents near the
// ground reach the narrowphase, and no contact point kept above the ground.
// Repeated here rather than shared because sharing it would need a header
// with Bullet types, which engine/ does not have.
ATTRIBUTE_ALIGNED16(class) QueryGroundShape : public btStaticPlaneShape {
 public:
  BT_DECLARE_ALIGNED_ALLOCATOR();
  QueryGroundShape() : btStaticPlaneShape(btVector3(0, 0, 1), 0) {}
  void getAabb(const btTransform&, btVector3& aabb_min, btVector3& aabb_max) const override {
    aabb_min.setValue(-BT_LARGE_FLOAT, -BT_LARGE_FLOAT, -BT_LARGE_FLOAT);
    aabb_max.setValue(BT_LARGE_FLOAT, BT_LARGE_FLOAT, 0);
  }
  btScalar getContactBreakingThreshold(btScalar) const override { return 0; }
};

}  // namespace

struct ContactQuery::Impl {
  // Destroyed in reverse order: the world first (it unregisters the objects),
  // then the objects, then the shapes and the machinery.
  double r_indiv = 0;
  int n = 0;
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSphereShape sphere;
  QueryGroundShape ground_shape;
  std::unique_ptr<btCollisionObject[]> objects;
  btCollisionObject ground_object;
  std::unique_ptr<btCollisionWorld> world;
  bool populated = false;
  std::vector<Contact> contacts;

  void populate();

  Impl(double r, int n_agents) : r_indiv(r), n(n_agents), sphere(r) {}
};

// Detection-only objects, as in PhysicsWorld's detection mode, at the
// positions already set.
void ContactQuery::Impl::populate() {
  for (int i = 0; i < n; ++i) {
    btCollisionObject& o = objects[i];
    o.setCollisionShape(&sphere);
    o.setUserIndex(i);
    o.forceActivationState(DISABLE_DEACTIVATION);
    o.setCollisionFlags(o.getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    world->addCollisionObject(&o, btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  }
  ground_object.setCollisionShape(&ground_shape);
  ground_object.getWorldTransform().setIdentity();
  ground_object.setUserIndex(kGround);
  ground_object.setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT | btCollisionObject::CF_NO_CONTACT_RESPONSE);
  world->addCollisionObject(&ground_object, btBroadphaseProxy::StaticFilter,
                            btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  ground_object.forceActivationState(ISLAND_SLEEPING);
  populated = true;
}

ContactQuery::ContactQuery(double r_indiv_m, int n_agents) {
  if (!(std::isfinite(r_indiv_m) && r_indiv_m > 0))
    throw std::invalid_argument("ContactQuery: r_indiv_m must be finite and > 0");
  if (n_agents < 0) throw std::invalid_argument("ContactQuery: n_agents must be >= 0");
  impl_ = std::make_unique<Impl>(r_indiv_m, n_agents);
  Impl& m = *impl_;
  m.world = std::make_unique<btCollisionWorld>(&m.dispatcher, &m.broadphase, &m.collision_config);
  m.objects.reset(new btCollisionObject[static_cast<std::size_t>(n_agents)]);
  // The objects enter the broadphase at the first detect(), at their first
  // positions: inserted at made-up ones (a line, a point) the Dbvt would
  // degenerate or pair everything.
  m.world->setForceUpdateAllAabbs(false);
  // As in the engine: it only changes which pairs reach the narrowphase.
  m.broadphase.setVelocityPrediction(1.0);
  // Unlike the engine's small steps, positions here may jump far between
  // calls (a coarsely recorded trajectory), so nearly every leaf leaves its
  // box each time. Colliding each moved leaf against both trees as it moves
  // (the default) then costs more than one tree-against-tree pass in
  // performDiscreteCollisionDetection: 20-25 % less time for the whole
  // audit at 10,000 agents moving 0.45 m per call (bench/bench_audit.cpp).
  // The pairs found are the same.
  m.broadphase.m_deferedcollide = true;
  m.contacts.reserve(static_cast<std::size_t>(n_agents));
}

ContactQuery::~ContactQuery() = default;

int ContactQuery::n_agents() const { return impl_->n; }
double ContactQuery::r_indiv_m() const { return impl_->r_indiv; }

const std::vector<Contact>& ContactQuery::detect(const std::vector<Vec3>& p) {
  Impl& m = *impl_;
  if (p.size() != static_cast<std::size_t>(m.n))
    throw std::invalid_argument("ContactQuery::detect: expected " + std::to_string(m.n) +
                                " positions, got " + std::to_string(p.size()));
  // Bullet must never see a NaN or inf (the object would silently drop out).
  for (int i = 0; i < m.n; ++i) {
    if (!p[i].allFinite())
      throw std::invalid_argument("ContactQuery::detect: non-finite position of agent " +
                                  std::to_string(i));
    btTransform& tr = m.objects[i].getWorldTransform();
    if (!m.populated) tr.setIdentity();
    tr.setOrigin(btVector3(p[i].x(), p[i].y(), p[i].z()));
  }
  if (!m.populated) m.populate();
  // Clear the manifolds first so that the contacts depend on these positions
  // only (physics_world.cpp, PhysicsWorld::Impl::detect, gives the reason).
  {
    const int nm = m.dispatcher.getNumManifolds();
    btPersistentManifold** ms = m.dispatcher.getInternalManifoldPointer();
    for (int k = 0; k < nm; ++k) ms[k]->clearManifold();
  }
  m.world->performDiscreteCollisionDetection();

  m.contacts.clear();
  const int nm = m.dispatcher.getNumManifolds();
  btPersistentManifold** ms = m.dispatcher.getInternalManifoldPointer();
  for (int k = 0; k < nm; ++k) {
    const btPersistentManifold* mf = ms[k];
    const int np = mf->getNumContacts();
    if (np == 0) continue;
    double d = mf->getContactPoint(0).getDistance();
    for (int j = 1; j < np; ++j) d = std::min(d, double(mf->getContactPoint(j).getDistance()));
    if (!(d < 0)) continue;
    const int i0 = mf->getBody0()->getUserIndex();
    const int i1 = mf->getBody1()->getUserIndex();
    Contact c;
    if (i0 == kGround || i1 == kGround) {
      c.a = i0 == kGround ? i1 : i0;
      c.b = kGround;
    } else {
      c.a = std::min(i0, i1);
      c.b = std::max(i0, i1);
    }
    c.depth_m = -d;
    m.contacts.push_back(c);
  }
  // Unique (a, b) keys: a deterministic order whatever Bullet's pair order.
  std::sort(m.contacts.begin(), m.contacts.end(), [](const Contact& x, const Contact& y) {
    return x.a < y.a || (x.a == y.a && x.b < y.b);
  });
  return m.contacts;
}

}  // namespace skyherd
