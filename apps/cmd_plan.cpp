// ibis plan WORLD [--planner NAME...] [--time S] [--iterations N] [--seed N] [--out DIR] [--benchmark RUNS]
// The exact optimum (visibility graph) and OMPL reference planners for the disc clearance model.
// --time bounds the whole command; --iterations bounds each planner's work instead (reproducible).
#include <chrono>
#include <iostream>

#include "commands.h"
#include "ibis/planning/ompl_planner.h"
#include "ibis/planning/plan_report.h"
#include "ibis/sensors/robot_file.h"
#include "ibis/world/world.h"

namespace ibis::apps {

void addPlanCommand(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand(
      "plan", "Plan from the world's start to its goal: exact shortest path and OMPL planners (RRT*, InformedRRT*, PRM*, BIT*), compared");
  struct Args {
    std::string world, robot{shippedDataFile("experiments/robots/ibis.yaml")}, out;
    std::vector<std::string> planners;
    double time_s{1.0}, margin_m{0.0};
    std::optional<std::uint64_t> iterations;
    std::uint32_t seed{1};
    unsigned benchmark_runs{0};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("world", a->world, "World file (maps/*.yaml)")->required()->check(inputFile());
  cmd->add_option("--planner", a->planners, "OMPL planners (default: all)")
      ->check(CLI::IsMember(planning::omplPlannerNames()));
  cmd->add_option("--time", a->time_s,
                  "Time budget of the whole command [s]: loading, the exact search, then the planners, which share what is left")
      ->check(decimal())->check(CLI::Range(0.001, 3600.0))->capture_default_str();
  cmd->add_option("--iterations", a->iterations, "Stop each planner after N iterations instead of --time (reproducible with --seed; not PRM*)")
      ->check(unsignedInteger())->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000000000}));
  cmd->add_option("--seed", a->seed, "OMPL seed (set once, before any planner exists)")
      ->check(unsignedInteger())->check(CLI::Range(std::uint32_t{1}, std::uint32_t{4294967295u}))->capture_default_str();
  cmd->add_option("--out", a->out, "Output directory: optimum.csv, <planner>.csv, plan.json (and benchmark.log)");
  cmd->add_option("--benchmark", a->benchmark_runs, "Also run ompl::tools::Benchmark with RUNS runs per planner (needs --out)")
      ->check(unsignedInteger())->check(CLI::Range(1u, 100000u));
  cmd->add_option("--robot", a->robot, "Robot file (footprint)")->check(inputFile())->capture_default_str();
  cmd->add_option("--margin", a->margin_m, "Extra clearance added to the footprint half-diagonal [m]")
      ->check(decimal())->check(CLI::Range(0.0, 5.0))->capture_default_str();
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      const auto t0 = std::chrono::steady_clock::now();
      planning::seedOmpl(a->seed);  // first: OMPL takes a seed only before any planner exists
      if (a->benchmark_runs > 0 && a->out.empty()) {
        std::cerr << "error: plan: --benchmark needs --out DIR\n";
        return 2;
      }
      const world::World w = world::loadWorld(a->world);
      const sensors::RobotDescription robot = sensors::loadRobot(a->robot);
      planning::PlanRequest rq;
      rq.start = w.start.position();
      rq.goal = w.goal_m;
      rq.radius_m = planning::footprintRadius(robot.platform.footprint()) + a->margin_m;
      rq.robot_height_m = robot.platform.body.height_m;
      rq.planners = a->planners.empty() ? planning::omplPlannerNames() : a->planners;
      rq.options.time_s = a->time_s;
      // What loading took comes off the budget; a 2 % reserve covers writing the outputs.
      rq.time_budget_s = 0.98 * a->time_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rq.options.iterations = a->iterations;
      rq.benchmark_runs = a->benchmark_runs;
      rq.seed = a->seed;
      rq.out_dir = a->out;
      const planning::PlanReport rep = planning::runPlanComparison(w, rq);
      std::cout << planning::formatPlanTable(rep);
      if (!a->out.empty()) std::cout << "results in " << a->out << "/\n";
      if (!rep.optimum && rep.optimum_timed_out) {
        bool any = false;
        for (const auto& r : rep.results) any = any || r.solved;
        if (any) return 0;
        std::cerr << "plan: no path found within --time " << a->time_s << " s (the exact search did not finish)\n";
        return 1;
      }
      if (!rep.optimum) {
        std::cerr << "plan: no collision-free path from the start to the goal for a robot disc of radius "
                  << rq.radius_m << " m\n";
        return 1;
      }
      return 0;
    };
  });
}

}  // namespace ibis::apps
