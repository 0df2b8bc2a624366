#include "engine/contact_query.hpp"

// Bullet's double-precision build, private to engine/ (see physics_world.cpp).
#include "engine/bullet_detection.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace skyherd {

struct ContactQuery::Impl {
  // Destroyed in reverse order: the world first (it unregisters the objects),
  // then the objects, then the shapes and the machinery.
  double r_indiv = 0;
  int n = 0;
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSphereShape sphere;
  engine_detail::GroundShape ground_shape;
  std::unique_ptr<btCollisionObject[]> objects;
  btCollisionObject ground_object;
  std::unique_ptr<btCollisionWorld> world;
  bool populated = false;
  std::vector<Contact> contacts;

  void populate();

  Impl(double r, int n_agents)
      : r_indiv(r), n(n_agents), collision_config(engine_detail::collision_pools(n_agents)), sphere(r) {}
};

// Detection-only objects, as in PhysicsWorld's detection mode, at the
// positions already set.
void ContactQuery::Impl::populate() {
  engine_detail::add_detection_objects(world.get(), objects.get(), n, &sphere, &ground_object, &ground_shape);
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
  engine_detail::detect_contacts(m.world.get(), &m.dispatcher, &m.contacts);
  return m.contacts;
}

}  // namespace skyherd
