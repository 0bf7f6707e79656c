// ibis drive WORLD --robot ROBOT --teleop SCRIPT.csv: scripted teleoperation drive, per-sensor summary.
#include <iostream>

#include "commands.h"
#include "ibis/teleop/teleop_script.h"
#include "ibis/experiment/drive.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/world.h"

namespace ibis::apps {

void addDriveCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("drive", "Drive the IBIS platform through a world from a time-stamped wheel-command file and print a per-sensor summary");
  struct Args {
    std::string world, robot{shippedDataFile("experiments/robots/ibis.yaml")}, teleop;
    double duration_s{-1.0}, dt_s{0.01};
    std::uint64_t seed{1};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("world", a->world, "World file (maps/*.yaml)")->required()->check(inputFile());
  cmd->add_option("--robot", a->robot, "Robot file")->check(inputFile())->capture_default_str();
  cmd->add_option("--teleop", a->teleop, "Operator command file: CSV t_s,left_mps,right_mps")->required()->check(inputFile());
  cmd->add_option("--duration", a->duration_s, "Seconds to drive (default: last command time + 1 s)")
      ->check(decimal())->check(CLI::Range(1e-3, 1e5));
  cmd->add_option("--dt", a->dt_s, "Simulation step [s]")->check(decimal())->check(CLI::Range(1e-4, 0.1))->capture_default_str();
  cmd->add_option("--seed", a->seed, "Master seed")->check(unsignedInteger())->capture_default_str();
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      const world::World w = world::loadWorld(a->world);
      const sensors::RobotDescription r = sensors::loadRobot(a->robot);
      const teleop::TeleopScript script = teleop::TeleopScript::loadFile(a->teleop);
      const double duration = a->duration_s > 0 ? a->duration_s : script.lastTime_s() + 1.0;
      const auto summary = experiment::runDrive(
          w, r,
          [&script](double t) {
            const WheelSpeeds u = script.commandAt(t);
            return WheelSpeeds{u.left_mps, u.right_mps};
          },
          duration, a->dt_s, a->seed);
      std::cout << experiment::formatDriveSummary(summary);
      return 0;
    };
  });
}

}  // namespace ibis::apps
