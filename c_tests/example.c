/* rigid's main job in one C program: compose poses, transform points with
 * their Jacobians, convert between the parameterizations, and propagate
 * uncertainty through a composition. Run it with
 * the README's first command. */
#include "rigid.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define DEG (3.14159265358979323846 / 180.0)

static void check(rigid_status s, const char *what) {
  if (s != RIGID_STATUS_OK) {
    fprintf(stderr, "%s: %s\n", what, rigid_status_str(s));
    exit(1);
  }
}

static void print_pose(const char *name, const rigid_pose3d *p) {
  double yaw, pitch, roll;
  check(rigid_pose3d_get_yaw_pitch_roll(p, &yaw, &pitch, &roll), "get_yaw_pitch_roll");
  printf("%-10s x=%10.6f y=%10.6f z=%10.6f  yaw=%11.6f pitch=%11.6f roll=%11.6f deg\n", name, p->x, p->y, p->z,
         yaw / DEG, pitch / DEG, roll / DEG);
}

static void print_matrix(const char *name, const double *m, int rows, int cols) {
  int r, c;
  printf("%s (%dx%d):\n", name, rows, cols);
  for (r = 0; r < rows; r++) {
    printf("   ");
    for (c = 0; c < cols; c++) printf(" %12.6f", m[r * cols + c]);
    printf("\n");
  }
}

int main(void) {
  rigid_pose3d a, b, ab, a_minus_b, a_inv;
  rigid_pose3d_quat qa, qb, qab;
  rigid_point3d local = {10, 11, 12}, global, back;
  rigid_quaternion q;
  double df_dpoint[9], df_dpose[18], df_dse3[18], dq_dr[12], dr_dq[12], h[16];
  double yaw, pitch, roll;

  printf("rigid %s\n\n-- poses (MRPT CPose3D) --\n", rigid_version());
  check(rigid_pose3d_from_xyz_yaw_pitch_roll(1, 2, 3, 30 * DEG, 10 * DEG, 60 * DEG, &a), "a");
  check(rigid_pose3d_from_xyz_yaw_pitch_roll(4, -5, 6, -20 * DEG, 40 * DEG, 5 * DEG, &b), "b");
  check(rigid_pose3d_compose_from(&a, &b, &ab), "compose");
  check(rigid_pose3d_inverse_compose_from(&a, &b, &a_minus_b), "inverse compose");
  check(rigid_pose3d_inverse(&a, &a_inv), "inverse");
  print_pose("a", &a);
  print_pose("b", &b);
  print_pose("a (+) b", &ab);
  print_pose("a (-) b", &a_minus_b);
  print_pose("inv(a)", &a_inv);
  check(rigid_pose3d_get_homogeneous_matrix(&ab, h), "homogeneous");
  print_matrix("a (+) b as a homogeneous matrix", h, 4, 4);

  printf("\n-- points --\n");
  check(rigid_pose3d_compose_point(&a, &local, &global, df_dpoint, df_dpose, df_dse3, 0), "compose_point");
  printf("a (+) (%g, %g, %g) = (%.9f, %.9f, %.9f)\n", local.x, local.y, local.z, global.x, global.y, global.z);
  print_matrix("d/d point", df_dpoint, 3, 3);
  print_matrix("d/d pose (x y z yaw pitch roll)", df_dpose, 3, 6);
  print_matrix("d/d se(3), left increment", df_dse3, 3, 6);
  check(rigid_pose3d_inverse_compose_point(&a, &global, &back, NULL, NULL, NULL), "inverse_compose_point");
  printf("back through (-) a: (%.12f, %.12f, %.12f)\n", back.x, back.y, back.z);

  printf("\n-- conversions --\n");
  check(rigid_pose3d_get_as_quaternion(&a, &q, dq_dr), "get_as_quaternion");
  printf("q(a) = (qr %.12f, qx %.12f, qy %.12f, qz %.12f)\n", q.qr, q.qx, q.qy, q.qz);
  print_matrix("dq/d(yaw pitch roll)", dq_dr, 4, 3);
  check(rigid_quaternion_rpy_and_jacobian(&q, &roll, &pitch, &yaw, dr_dq), "rpy");
  printf("back to yaw/pitch/roll: %.12f %.12f %.12f deg\n", yaw / DEG, pitch / DEG, roll / DEG);
  print_matrix("d(yaw pitch roll)/dq", dr_dq, 3, 4);

  /* At gimbal lock: pitch = 90 deg - 1e-9 rad, where MRPT's q->YPR snaps to 90 deg. */
  {
    rigid_pose3d lock, again;
    rigid_quaternion ql;
    check(rigid_pose3d_from_xyz_yaw_pitch_roll(0, 0, 0, 0.3, 90 * DEG - 1e-9, -0.2, &lock), "lock");
    check(rigid_pose3d_get_as_quaternion(&lock, &ql, NULL), "lock q");
    check(rigid_pose3d_from_quaternion_and_translation(&ql, 0, 0, 0, &again), "lock back");
    check(rigid_pose3d_get_yaw_pitch_roll(&again, &yaw, &pitch, &roll), "lock ypr");
    printf("near gimbal lock: pitch = pi/2 - %.3e, yaw - roll = %.15f (given 0.5)\n", 90 * DEG - pitch, yaw - roll);
  }

  printf("\n-- quaternion poses (MRPT CPose3DQuat) --\n");
  check(rigid_pose3d_quat_from_pose3d(&a, &qa), "qa");
  check(rigid_pose3d_quat_from_pose3d(&b, &qb), "qb");
  check(rigid_pose3d_quat_compose_from(&qa, &qb, &qab), "quat compose");
  printf("qa (+) qb = [%.9f %.9f %.9f | %.12f %.12f %.12f %.12f]\n", qab.x, qab.y, qab.z, qab.qr, qab.qx, qab.qy,
         qab.qz);
  {
    double dpose7[21];
    check(rigid_pose3d_quat_compose_point(&qa, &local, &global, NULL, dpose7), "quat compose_point");
    printf("qa (+) point = (%.9f, %.9f, %.9f)\n", global.x, global.y, global.z);
    print_matrix("d/d pose (x y z qr qx qy qz)", dpose7, 3, 7);
  }

  printf("\n-- uncertain poses (MRPT CPose3DPDFGaussian) --\n");
  {
    /* MRPT's golden case: C = diag(0.1,0.2,0.3,0.01,0.02,0.03)^2, C01 = 0.005, C35 = 1e-4. */
    const double sd[6] = {0.1, 0.2, 0.3, 0.01, 0.02, 0.03};
    rigid_pose3d_pdf_gaussian ga, gb, gab;
    rigid_pose3d_quat_pdf_gaussian g7;
    rigid_point3d_pdf_gaussian lp, gp;
    double d;
    int i;
    ga.mean = a;
    gb.mean = b;
    for (i = 0; i < 36; i++) ga.cov[i] = i % 7 == 0 ? sd[i / 7] * sd[i / 7] : 0;
    ga.cov[1] = ga.cov[6] = 0.005;
    ga.cov[3 * 6 + 5] = ga.cov[5 * 6 + 3] = 1e-4;
    for (i = 0; i < 36; i++) gb.cov[i] = ga.cov[i];
    check(rigid_pose3d_pdf_gaussian_compose(&ga, &gb, &gab), "pdf compose");
    print_pose("A (+) B", &gab.mean);
    printf("cov diag  ");
    for (i = 0; i < 6; i++) printf(" %.9g", gab.cov[7 * i]);
    printf("\n");
    check(rigid_pose3d_pdf_gaussian_mahalanobis_distance_to(&ga, &gb, &d), "mahalanobis");
    printf("Mahalanobis distance A to B = %.6f\n", d);
    check(rigid_pose3d_quat_pdf_gaussian_from_pose3d_pdf_gaussian(&ga, RIGID_CONVERSION_LINEAR, NULL, &g7), "6D -> 7D");
    printf("A as 7D: var(qr qx qy qz) = %.6g %.6g %.6g %.6g\n", g7.cov[24], g7.cov[32], g7.cov[40], g7.cov[48]);
    lp.mean = local;
    for (i = 0; i < 9; i++) lp.cov[i] = i % 4 == 0 ? 0.01 : 0;
    check(rigid_pose3d_pdf_gaussian_compose_point(&ga, &lp, &gp), "pose (+) point");
    printf("A (+) uncertain point = (%.6f, %.6f, %.6f), std (%.4f, %.4f, %.4f)\n", gp.mean.x, gp.mean.y, gp.mean.z,
           sqrt(gp.cov[0]), sqrt(gp.cov[4]), sqrt(gp.cov[8]));
  }
  return 0;
}
