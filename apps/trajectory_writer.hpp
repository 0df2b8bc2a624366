#pragma once
// trajectory.csv: header step,t,agent,role,x,y,z,vx,vy,vz,ax,ay,az; one row
// per agent per recorded step; a is the acceleration applied at that step.
#include <cstdio>
#include <string>
#include <vector>

#include "core/state.hpp"

namespace skyherd {

class TrajectoryWriter {
 public:
  explicit TrajectoryWriter(const std::string& path);
  ~TrajectoryWriter();
  void write(const WorldState& st, double t_s, const std::vector<Vec3>& a_mps2);
  void close();  // flushes; throws on a write error

 private:
  void flush();
  std::string path_;
  std::FILE* f_ = nullptr;
  std::string buf_;
};

}  // namespace skyherd
