#include <stdio.h>
#include "rigid.h"
int main(void) {
  rigid_pose3d a = RIGID_POSE3D_IDENTITY, c;
  rigid_point3d l = {1.0, 2.0, 3.0}, g;
  if (rigid_pose3d_compose_from(&a, &a, &c) != RIGID_STATUS_OK) return 1;
  if (rigid_pose3d_compose_point(&c, &l, &g, NULL, NULL, NULL, 0) != RIGID_STATUS_OK) return 1;
  printf("%s %g %g %g\n", rigid_version(), g.x, g.y, g.z);
  return !(g.x == 1.0 && g.y == 2.0 && g.z == 3.0);
}
