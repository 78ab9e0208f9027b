// Commands that drive the joint actuator (docs/model.md "Commands"; `joint.instance.cl`
// move-joint, move-joint-list, move-joint-mult, run-joint; Figure 6.1's
// open-loop voltage). Plain parameter structs; JointCommandSequencer runs them.
#pragma once

#include <variant>
#include <vector>

namespace aquasim::joint_actuator {

// Completion and entry settings shared by the move commands (move-joint).
struct MoveSettings {
  double order_step_rev = 0.015;         // entered per control update [rev]
  double completion_error = 0.05;        // |count| below this [rad]
  double completion_motor_speed = 10.0;  // |ω_m| below this [rad/s]
  double move_timeout = 30.0;            // a move not complete by then fails [s]
  double entry_rate = 0.0;  // continuous controller's ramp [rev/s], 0: order_step_rev/T_c

  template <class A>
  void Visit(A& a) {
    a.Number("order_step_rev", order_step_rev,
             {.doc = "order entered into the pulse counter per control "
                     "update; the last piece is the remainder",
              .unit = "rev",
              .min = 0.0,
              .max = 1e3,
              .min_exclusive = true});
    a.Number("completion_error", completion_error,
             {.doc = "a move is complete when |count| is below this and "
                     "|motor speed| below completion_motor_speed",
              .unit = "rad",
              .min = 0.0,
              .max = 1e3,
              .min_exclusive = true});
    a.Number("completion_motor_speed", completion_motor_speed,
             {.doc = "motor speed bound of the completion test",
              .unit = "rad/s",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.Number("move_timeout", move_timeout,
             {.doc = "a move not complete this long after it started fails "
                     "the run",
              .unit = "s",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.Number("entry_rate", entry_rate,
             {.doc = "continuous controller: rate at which a move is entered as a ramp (0: "
                     "order_step_rev per control period, 15 rev/s by default)",
              .unit = "rev/s",
              .min = 0.0,
              .max = 1e6});
  }
};

struct MoveListCommand {
  static constexpr const char* kType = "move_list";
  static constexpr const char* kDoc =
      "move-joint-list: joint moves in sequence, each starting when the "
      "previous one completes";
  std::vector<double> moves_rev{0.25, 0.5, -1.0, -0.5, 1.0, 3.0};
  MoveSettings settings;

  template <class A>
  void Visit(A& a) {
    a.NumberList("moves_rev", moves_rev,
                 {.doc = "joint moves (relative), in joint revolutions",
                  .unit = "rev",
                  .min_items = 1,
                  .max_items = 100000,
                  .min = -1e4,
                  .max = 1e4});
    settings.Visit(a);
  }
};

struct RepeatMoveCommand {
  static constexpr const char* kType = "repeat_move";
  static constexpr const char* kDoc =
      "move-joint-mult: the same joint move repeated `repeat` times";
  double move_rev = 0.25;
  int repeat = 4;
  MoveSettings settings;

  template <class A>
  void Visit(A& a) {
    a.Number("move_rev", move_rev,
             {.doc = "joint move (relative), in joint revolutions",
              .unit = "rev",
              .required = true,
              .min = -1e4,
              .max = 1e4});
    a.Integer("repeat", repeat, {.doc = "number of repetitions", .min = 1, .max = 100000});
    settings.Visit(a);
  }
};

struct SpeedCommand {
  static constexpr const char* kType = "speed";
  static constexpr const char* kDoc =
      "run-joint: orders of speed*T_c per control update until the joint "
      "speed is within speed_tolerance of the ordered speed; the orders "
      "continue after that";
  double joint_speed_rpm = 10.0;
  double speed_tolerance = 0.1;
  double timeout = 60.0;

  template <class A>
  void Visit(A& a) {
    a.Number("joint_speed_rpm", joint_speed_rpm,
             {.doc = "ordered joint speed, in joint RPM (the thesis demo "
                     "asks for 15, more than this load allows)",
              .unit = "rpm",
              .required = true,
              .min = -1e5,
              .max = 1e5});
    a.Number("speed_tolerance", speed_tolerance,
             {.doc = "the command completes when |ordered - joint speed| is "
                     "below this",
              .unit = "rad/s",
              .min = 0.0,
              .max = 1e4,
              .min_exclusive = true});
    a.Number("timeout", timeout,
             {.doc = "the run fails if the speed is not reached by then",
              .unit = "s",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
  }
};

struct OpenLoopCommand {
  static constexpr const char* kType = "open_loop";
  static constexpr const char* kDoc =
      "a constant source voltage on the motor (Figure 6.1); no pulse "
      "counter, no driver feedback, no completion";
  double source_voltage = 75.0;

  template <class A>
  void Visit(A& a) {
    a.Number("source_voltage", source_voltage,
             {.doc = "source voltage V_s applied to the motor (before the "
                     "brush drop)",
              .unit = "V",
              .required = true,
              .min = -1e5,
              .max = 1e5});
  }
};

using JointCommand =
    std::variant<MoveListCommand, RepeatMoveCommand, SpeedCommand, OpenLoopCommand>;

}  // namespace aquasim::joint_actuator
