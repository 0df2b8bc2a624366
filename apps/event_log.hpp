#pragma once
// events.csv: contacts (with their end and deepest penetration), navigator
// mode changes and the goal being reached, in step order. Header:
// step,t,kind,agent_a,agent_b,end_step,end_t,value,detail
#include <cstdint>
#include <string>
#include <vector>

#include "engine/physics_world.hpp"

namespace skyherd {

struct Event {
  std::int64_t step = 0;
  std::string kind;     // contact, ground_contact, mode_change, goal_reached
  int agent_a = -1;     // -1: not applicable
  int agent_b = -1;
  std::int64_t end_step = -1;
  double value = 0;     // contact: max penetration [m]; goal_reached: time [s]
  std::string detail;
};

class EventLog {
 public:
  void add(Event e) { events_.push_back(std::move(e)); }
  void add_contacts(const std::vector<ContactEvent>& contacts);
  // Writes the events sorted by step (stable), times from dt.
  void write_csv(const std::string& path, double dt_s) const;
  const std::vector<Event>& events() const { return events_; }

 private:
  std::vector<Event> events_;
};

}  // namespace skyherd
