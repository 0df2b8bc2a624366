#include "agents/sheep_behaviour.hpp"

#include <algorithm>

#include "agents/sheep_model.hpp"
#include "agents/strombom_sheep.hpp"
#include "world/scenario_obstacles.hpp"

namespace skyherd {

std::unique_ptr<SheepBehaviour> make_sheep_behaviour(const Scenario& s, SheepModelType type,
                                                     double dt_s, SheepBehaviourUse use) {
  // The tracking time constant may not be shorter than the model's own step
  // (tau >= dt holds for the world's; the internal model may step coarser).
  const double tau_s = std::max(s.sheep.model.tau_s, dt_s);
  switch (type) {
    case SheepModelType::ReferenceVelocity:
    case SheepModelType::PositionOnly: {
      SheepModelParams m = s.sheep.model;
      m.tau_s = tau_s;
      auto model = std::make_unique<SheepModel>(m, s.sheep.limits, s.r_safe_m,
                                                s.sheep.sensing_radius_m,
                                                type == SheepModelType::ReferenceVelocity);
      // Indexed for the sheep's one query radius, R_s.
      model->set_obstacles(scenario_obstacle_set(s, s.sheep.sensing_radius_m));
      return model;
    }
    case SheepModelType::Strombom:
      return std::make_unique<StrombomSheep>(s.sheep.strombom, s.sheep.limits, tau_s,
                                             s.sheep.sensing_radius_m, dt_s, s.seed, use);
  }
  return nullptr;
}

std::unique_ptr<SheepBehaviour> make_world_sheep_behaviour(const Scenario& s) {
  return make_sheep_behaviour(s, s.sheep.model_type, s.dt_s, SheepBehaviourUse::World);
}

SheepModelType internal_model_type(const Scenario& s) {
  switch (s.navigator.internal_model) {
    case InternalModelType::Same: return s.sheep.model_type;
    case InternalModelType::ReferenceVelocity: return SheepModelType::ReferenceVelocity;
    case InternalModelType::PositionOnly: return SheepModelType::PositionOnly;
    case InternalModelType::Strombom: return SheepModelType::Strombom;
  }
  return s.sheep.model_type;
}

const char* sheep_model_type_name(SheepModelType t) {
  switch (t) {
    case SheepModelType::ReferenceVelocity: return "reference_velocity";
    case SheepModelType::PositionOnly: return "position_only";
    case SheepModelType::Strombom: return "strombom";
  }
  return "?";
}

}  // namespace skyherd
