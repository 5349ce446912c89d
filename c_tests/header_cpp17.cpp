// rigid.h as C++17: compiled with -Wall -Wextra -pedantic -Werror by CMake
// (target header_cpp17), never run.
#include "rigid.h"

int main() {
  rigid_pose3d p;
  return rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, 0, 0, 0, &p) == RIGID_STATUS_OK ? 0 : 1;
}
