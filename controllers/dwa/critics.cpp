// The list of critics J sums, in the paper's order (eq. (cost)).
#include "controllers/dwa/critics.hpp"

namespace skyherd {

std::vector<std::unique_ptr<Critic>> make_critics(const DwaCriticParams& p) {
  std::vector<std::unique_ptr<Critic>> out;
  out.push_back(std::make_unique<VelocityCritic>(p.velocity));
  out.push_back(std::make_unique<PositionCritic>(p.position));
  out.push_back(std::make_unique<ObservationCritic>(p.observation));
  out.push_back(std::make_unique<SplitCritic>(p.split));
  out.push_back(std::make_unique<ClearanceCritic>(p.clearance));
  out.push_back(std::make_unique<AltitudeCritic>(p.altitude));
  return out;
}

}  // namespace skyherd
