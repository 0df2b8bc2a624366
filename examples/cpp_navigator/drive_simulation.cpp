// Driving skyherd's Simulation from your own program, built against the
// installed libraries (find_package(skyherd), skyherd::skyherd):
//
//   drive_simulation SCENARIO.yaml TRAJECTORY.csv [key.path=value ...]
//
// loads the scenario as `skyherd run` does (the same strict errors), steps
// it with its own navigator (a plugin here, or any built-in type) and
// records trajectory.csv with skyherd's own recorder: the same bytes as
// `skyherd run`'s trajectory.csv of that scenario.
#include <iostream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "recorders/trajectory_recorder.hpp"
#include "scenarios/scenario_io.hpp"
#include "sim/simulation.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: drive_simulation SCENARIO.yaml TRAJECTORY.csv [key.path=value ...]\n";
    return 2;
  }
  try {
    const skyherd::Scenario s = skyherd::load_scenario(argv[1], std::vector<std::string>(argv + 3, argv + argc));
    skyherd::Simulation sim(s);
    skyherd::TrajectoryRecorder trajectory(argv[2]);
    sim.add_recorder(&trajectory);
    while (sim.step()) {
    }
    const skyherd::RunOutcome out = sim.finish();
    std::cout << "steps " << out.steps << ", success " << (out.success ? "yes" : "no") << ", navigator saturations "
              << out.navigator_saturations << "\n";
  } catch (const skyherd::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "drive_simulation: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
