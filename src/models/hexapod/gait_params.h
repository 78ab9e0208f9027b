// Parameters of the walking gait (`joints.gait` of the servo hexapod;
// docs/model.md "Hexapod, the gait"): a periodic wave gait by its duty
// factor β (the fraction of a cycle a foot is on the ground) and each leg's
// lift-off phase, walked at a body velocity (forward, sideways, yaw rate)
// with a cycle time or a stride length, a step height and a body height,
// started from the standing stance with a ramp. Presets: tripod (β = ½,
// legs 1, 3, 5 against 2, 4, 6), ripple (β = ⅔, opposite legs together,
// pairs a third of a cycle apart), wave (β = ⅚, one leg at a time around
// the body). With `transfer_speed` the duty factor follows from the body
// speed as in Yoneda and Suzuki's gait algorithm for Aquarobot,
// β = v_t / (v_t + v_b) (v_t: the feet's mean speed relative to the body
// in transfer; 0.25 m/s, with the 0.05 m/s default body speed, gives the
// wave gait's ⅚). Lengths in m, speeds in m/s, times in s.
#pragma once

#include <string>
#include <vector>

#include "models/hexapod/gait_patterns.h"

namespace aquasim::hexapod {

struct GaitParams {
  std::string pattern = "tripod";
  double duty_factor = 0.0;             // β; 0: the pattern's (or from transfer_speed)
  std::vector<double> phases;           // lift-off phase of legs 1-6 [cycles]; empty: the pattern's
  double transfer_speed = 0.0;          // v_t [m/s]; > 0: β = v_t / (v_t + v_b)
  double forward_speed = 0.05;          // body x [m/s]
  double sideways_speed = 0.0;          // body y [m/s]
  double yaw_rate = 0.0;                // [rad/s]
  double cycle_time = 0.0;              // [s]; 0: from stride_length
  double stride_length = 0.0;           // body travel per cycle [m]; 0: from cycle_time
  double step_height = 0.10;            // foot lift at mid-transfer [m]
  double body_height = 0.0;             // [m]; 0: the stance's (0.8002 m)
  double start_time = 0.5;              // standing before the ramp [s]
  double ramp_time = 1.0;               // ramp from standing to the full gait [s]
  double timing_tolerance = 0.01;       // a touchdown further off the plan is early/late [s]
  std::string motor_limits = "refuse";  // a gait beyond the motors' top rates: refused, or lag

  template <class A>
  void Visit(A& a) {
    a.Keyword("pattern", pattern, GaitPatternKeywords(), {.doc = GaitPatternDoc()});
    a.Number("duty_factor", duty_factor,
             {.doc = "fraction of a cycle each foot is on the ground (0: the pattern's, or "
                     "from transfer_speed)",
              .unit = "1",
              .min = 0.0,
              .max = 1.0,
              .max_exclusive = true});
    a.NumberList("phases", phases,
                 {.doc = "lift-off phase of legs 1-6 within the cycle (empty: the pattern's)",
                  .unit = "1",
                  .max_items = 6,
                  .min = 0.0,
                  .max = 1.0});
    a.Number("transfer_speed", transfer_speed,
             {.doc = "mean foot speed relative to the body in transfer: with it the duty "
                     "factor is v_t / (v_t + v_b) (Yoneda and Suzuki; 0: not used)",
              .unit = "m/s",
              .min = 0.0,
              .max = 100.0});
    a.Number("forward_speed", forward_speed,
             {.doc = "body velocity along body x", .unit = "m/s", .min = -10.0, .max = 10.0});
    a.Number("sideways_speed", sideways_speed,
             {.doc = "body velocity along body y", .unit = "m/s", .min = -10.0, .max = 10.0});
    a.Number(
        "yaw_rate", yaw_rate,
        {.doc = "turning rate about the vertical", .unit = "rad/s", .min = -10.0, .max = 10.0});
    a.Number(
        "cycle_time", cycle_time,
        {.doc = "gait cycle time (give it or stride_length)", .unit = "s", .min = 0.0, .max = 1e4});
    a.Number("stride_length", stride_length,
             {.doc = "body travel per cycle (give it or cycle_time)",
              .unit = "m",
              .min = 0.0,
              .max = 100.0});
    a.Number("step_height", step_height,
             {.doc = "foot lift at mid-transfer", .unit = "m", .min = 0.0, .max = 10.0});
    a.Number("body_height", body_height,
             {.doc = "body centre height over the feet's ground (0: the standing stance's)",
              .unit = "m",
              .min = 0.0,
              .max = 100.0});
    a.Number("start_time", start_time,
             {.doc = "time standing before the ramp starts", .unit = "s", .min = 0.0, .max = 1e6});
    a.Number("ramp_time", ramp_time,
             {.doc = "ramp from standing to the full gait speed and body height (smooth)",
              .unit = "s",
              .min = 0.0,
              .max = 1e6});
    a.Keyword("motor_limits", motor_limits, {"refuse", "lag"},
              {.doc = "a gait whose joint rates exceed the motors' top rates (unloaded, at the "
                      "75 V clip, against their friction): refuse it at load, or run it with "
                      "the legs lagging where their drivers clip (clipped_fraction, "
                      "tracking_max and the late touchdowns record it)"});
    a.Number("timing_tolerance", timing_tolerance,
             {.doc = "a touchdown further than this from the gait's plan is recorded as early "
                     "or late (touchdown_off_plan events)",
              .unit = "s",
              .min = 0.0,
              .max = 1e3});
  }
};

}  // namespace aquasim::hexapod
