#pragma once
// Contacts of spheres at given positions, with no motion: Bullet's broadphase
// and narrowphase over one sphere of radius r_indiv per agent and the ground
// plane z = 0. Same definition, depths and order as PhysicsWorld::contacts()
// (docs/engine.md, "Contact definition"), for positions that come from
// elsewhere, e.g. a recorded trajectory (audit/). The world is built once and
// reused: each detect() moves the spheres and runs one detection.
// No Bullet type appears in this header.
#include <memory>
#include <vector>

#include "core/vec.hpp"
#include "engine/physics_world.hpp"  // Contact, kGround

namespace skyherd {

class ContactQuery {
 public:
  // Throws std::invalid_argument unless r_indiv_m is finite and > 0 and
  // n_agents >= 0.
  ContactQuery(double r_indiv_m, int n_agents);
  ~ContactQuery();
  ContactQuery(const ContactQuery&) = delete;
  ContactQuery& operator=(const ContactQuery&) = delete;

  // Contacts at positions p (p.size() == n_agents, all finite, else
  // std::invalid_argument), one per touching pair: agent pairs (a < b) with
  // |p_a - p_b| < 2 r_indiv, depth 2 r_indiv - |p_a - p_b|, and ground
  // contacts {agent, kGround} with z < r_indiv, depth r_indiv - z. Sorted by
  // (a, b) with kGround = -1. Indices are positions in p. The reference stays
  // valid until the next call.
  const std::vector<Contact>& detect(const std::vector<Vec3>& p);

  int n_agents() const;
  double r_indiv_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyherd
