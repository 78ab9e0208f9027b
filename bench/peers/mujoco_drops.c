/* The aquasim drop study (bench/peers/drops_euler.yaml) in MuJoCo, as an
 * end-to-end peer for bench/compare_peers.sh: the C++ droptest robot of the
 * Aquarobot thesis (a 500 kg cylinder, r 0.30 m, h 0.50 m, six legs at
 * 0°, 60°, ..., 300°, L0 0.375, L1 0.20, L2 0.52, L3 1.02 m, stance
 * (0°, 25°, −115°), joints τ = −K(θ − θ0) − D θ̇ with K 500 N·m/rad and
 * D 50 N·m·s/rad) dropped from 0–1 m onto flat ground, 10 s at 1 ms.
 *
 * What differs from aquasim's model, and why (docs/performance.md):
 * MuJoCo has no massless legs, so each link is a light capsule (0.2 kg,
 * 3.6 kg in all, 0.7 % of the body); its feet hold by friction (μ 2,
 * elliptic cones, impratio 10, and the noslip solver: without it the soft
 * contact lets the feet creep outward 13 cm and the robot stands 8 cm
 * low), not by a pin; its contact is soft (solref 5 ms), so a foot sinks
 * about 3.5 mm. The standing height and the lowest height of each drop are
 * printed, for the agreement check.
 *
 * Usage: mujoco_drops [DROPS [SECONDS]]   (default 100 drops of 10 s)
 * Prints one line per drop (height, lowest and final body height [m]),
 * then "wall S" (the seconds of the stepping loop, model compiled once).
 */
#include <math.h>
#include <mujoco/mujoco.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

static const double kPi = 3.14159265358979323846;
static const double kL0 = 0.375, kL1 = 0.20, kL2 = 0.52, kL3 = 1.02;
static const double kTheta2 = 25.0, kTheta23 = -90.0; /* stance, degrees */
static const double kFootRadius = 0.02, kLinkMass = 0.2;

/* Height of the body centre above the ground with level feet just touching
 * (aquasim's z0 = L2·sin θ2 − L3 at drop height 0). */
static double TouchingHeight(void) { return kL3 - kL2 * sin(kTheta2 * kPi / 180.0); }

/* One leg: the hip (joint 1, vertical axis) at L0 along its bearing, the
 * knee joints about the leg plane's normal; positive θ2 raises the thigh. */
static void WriteLeg(FILE* f, int n) {
  const double bearing = 60.0 * n, b = bearing * kPi / 180.0;
  const double t2 = kTheta2 * kPi / 180.0, t23 = kTheta23 * kPi / 180.0;
  const double knee_x = kL2 * cos(t2), knee_z = kL2 * sin(t2);
  const double shin = kL3 - kFootRadius;
  fprintf(f,
          "<body pos='%.9f %.9f 0' euler='0 0 %.6f'>\n"
          " <joint name='leg%d_hip' axis='0 0 1'/>\n"
          " <geom type='capsule' fromto='0 0 0 %.9f 0 0' size='0.03' mass='%g'/>\n"
          " <body pos='%.9f 0 0'>\n"
          "  <joint name='leg%d_knee1' axis='0 -1 0'/>\n"
          "  <geom type='capsule' fromto='0 0 0 %.9f 0 %.9f' size='0.03' mass='%g'/>\n"
          "  <body pos='%.9f 0 %.9f'>\n"
          "   <joint name='leg%d_knee2' axis='0 -1 0'/>\n"
          "   <geom type='capsule' fromto='0 0 0 %.9f 0 %.9f' size='0.02' mass='%g'/>\n"
          "   <geom type='sphere' pos='%.9f 0 %.9f' size='%g' mass='0.01'/>\n"
          "  </body>\n </body>\n</body>\n",
          kL0 * cos(b), kL0 * sin(b), bearing, n + 1, kL1, kLinkMass, kL1, n + 1, knee_x, knee_z,
          kLinkMass, knee_x, knee_z, n + 1, shin * cos(t23), shin * sin(t23), kLinkMass,
          shin * cos(t23), shin * sin(t23), kFootRadius);
}

/* The model as MJCF, written to a temporary file (MuJoCo 2.2 loads XML from
 * files). Returns the compiled model, or exits with MuJoCo's message. */
static mjModel* BuildModel(void) {
  char path[] = "/tmp/aquasim_peer_XXXXXX.xml";
  const int fd = mkstemps(path, 4);
  FILE* f = fd >= 0 ? fdopen(fd, "w") : NULL;
  if (f == NULL) {
    perror("mujoco_drops: temporary MJCF file");
    exit(2);
  }
  const double m = 500.0, r = 0.30, h = 0.50;
  fprintf(f,
          "<mujoco model='aquarobot_drop'>\n"
          "<option timestep='0.001' gravity='0 0 -9.8' integrator='Euler' cone='elliptic' "
          "impratio='10' noslip_iterations='5'/>\n"
          "<default><joint type='hinge' stiffness='500' damping='50' springref='0'/>\n"
          "<geom friction='2 0.01 0.001' solref='0.005 1' contype='0' conaffinity='0'/></default>\n"
          "<worldbody>\n"
          "<geom type='plane' size='10 10 0.1' contype='1' conaffinity='1'/>\n"
          "<body name='body' pos='0 0 1'>\n<freejoint/>\n"
          "<inertial pos='0 0 0' mass='%g' diaginertia='%.9f %.9f %.9f'/>\n"
          "<geom type='cylinder' size='%g %g' mass='0'/>\n",
          m, m * (r * r / 4 + h * h / 12), m * (r * r / 4 + h * h / 12), m * r * r / 2, r, h / 2);
  for (int n = 0; n < 6; ++n) WriteLeg(f, n);
  fprintf(f, "</body>\n</worldbody>\n</mujoco>\n");
  fclose(f);
  /* Only the feet touch the ground (a foot sphere collides with the plane). */
  char error[1000] = "";
  mjModel* model = mj_loadXML(path, NULL, error, sizeof(error));
  unlink(path);
  if (model == NULL) {
    fprintf(stderr, "mujoco_drops: %s\n", error);
    exit(2);
  }
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_type[g] == mjGEOM_SPHERE) {
      model->geom_contype[g] = 1;
      model->geom_conaffinity[g] = 1;
    }
  }
  return model;
}

int main(int argc, char** argv) {
  const int drops = argc > 1 ? atoi(argv[1]) : 100;
  const double seconds = argc > 2 ? atof(argv[2]) : 10.0;
  if (drops < 1 || !(seconds > 0)) {
    fprintf(stderr, "usage: mujoco_drops [DROPS [SECONDS]]\n");
    return 2;
  }
  mjModel* model = BuildModel();
  mjData* data = mj_makeData(model);
  const long steps = lround(seconds / model->opt.timestep);
  struct timespec start, end;
  double wall = 0;
  for (int i = 0; i < drops; ++i) {
    const double drop = drops > 1 ? (double)i / (drops - 1) : 0.0;
    mj_resetData(model, data);
    data->qpos[2] = TouchingHeight() + drop; /* at rest, feet level */
    double lowest = data->qpos[2];
    clock_gettime(CLOCK_MONOTONIC, &start);
    for (long s = 0; s < steps; ++s) {
      mj_step(model, data);
      if (data->qpos[2] < lowest) lowest = data->qpos[2];
    }
    clock_gettime(CLOCK_MONOTONIC, &end);
    wall += (double)(end.tv_sec - start.tv_sec) + 1e-9 * (double)(end.tv_nsec - start.tv_nsec);
    printf("drop %.6f lowest %.6f final %.6f\n", drop, lowest, data->qpos[2]);
  }
  printf("wall %.6f\n", wall);
  mj_deleteData(data);
  mj_deleteModel(model);
  return 0;
}
