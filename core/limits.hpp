#pragma once
// Motion caps of one role (paper eqs. (sheep) and (dog)): horizontal speed and
// acceleration bounded in norm, vertical ones by separate up and down bounds.
namespace skyherd {

struct MotionLimits {
  double v_max_hor_mps = 0;   // ||v_hor|| <= v_max_hor
  double v_max_up_mps = 0;    // v_z <= v_max_up
  double v_max_down_mps = 0;  // v_z >= -v_max_down
  double a_max_hor_mps2 = 0;  // ||a_hor|| <= a_max_hor
  double a_max_up_mps2 = 0;   // a_z <= a_max_up
  double a_max_down_mps2 = 0; // a_z >= -a_max_down
};

}  // namespace skyherd
