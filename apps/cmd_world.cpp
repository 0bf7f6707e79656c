// ibis world export WORLD --octomap FILE.bt [--scene FILE.3Dscene]
// ibis world generate KIND --seed N [--difficulty D] --out W.yaml
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "ibis/interop/octomap_export.h"
#include "ibis/interop/scene.h"
#include "ibis/io/files.h"
#include "ibis/world/world.h"
#include "ibis/worldgen/generator.h"

namespace ibis::apps {

namespace {

void addGenerateCommand(CLI::App& world_cmd, Commands& commands) {
  auto* cmd = world_cmd.add_subcommand("generate", "Generate a world of a kind, solvable for the robot's footprint, with its difficulty metrics (docs/worlds.md)");
  struct Args {
    std::string kind, out;
    std::uint64_t seed{1};
    double difficulty{0.5};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("kind", a->kind, "World kind")->required()->check(CLI::IsMember(worldgen::kinds()));
  cmd->add_option("--seed", a->seed, "Seed (the same kind, seed and difficulty give the same file)")
      ->required()->check(unsignedInteger());
  cmd->add_option("--difficulty", a->difficulty, "Difficulty in [0, 1]")->check(decimal())->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--out", a->out, "Output world file (.yaml)")->required();
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      worldgen::GenerateOptions o;
      o.kind = a->kind;
      o.seed = a->seed;
      o.difficulty = a->difficulty;
      const world::World w = worldgen::generate(o);
      const std::string dir = std::filesystem::path(a->out).parent_path().string();
      if (!dir.empty()) io::createDirectories(dir);
      io::writeFileAtomically(a->out, worldgen::worldYaml(w));
      const auto& g = w.generated;
      std::cout << "wrote " << a->out << ": " << w.obstacleCount() << " obstacles, optimum " << g.optimum_length_m
                << " m (ratio " << g.path_ratio << "), min clearance " << g.min_clearance_m << " m, dispersion "
                << g.dispersion << ", turns " << g.turns << (g.attempt > 0 ? ", attempt " + std::to_string(g.attempt) : "")
                << "\n";
      return 0;
    };
  });
}

}  // namespace

void addWorldCommand(CLI::App& app, Commands& commands) {
  auto* world_cmd = app.add_subcommand("world", "World tools");
  world_cmd->require_subcommand(1);
  addGenerateCommand(*world_cmd, commands);
  auto* cmd = world_cmd->add_subcommand("export", "Export a world as an OctoMap (.bt, readable by octomap-tools/octovis) and/or an MRPT 3D scene (.3Dscene)");
  struct Args {
    std::string world, octomap, scene;
    double resolution_m{0.1};
    bool ground{false};
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("world", a->world, "World file (maps/*.yaml)")->required()->check(inputFile());
  cmd->add_option("--octomap", a->octomap, "Output OctoMap binary tree (.bt)");
  cmd->add_option("--scene", a->scene, "Output MRPT scene (.3Dscene)");
  cmd->add_option("--resolution", a->resolution_m, "OctoMap voxel size [m]")->check(decimal())->check(CLI::Range(0.01, 2.0))->capture_default_str();
  cmd->add_flag("--ground", a->ground, "Also voxelise the ground layer (with holes cut out)");
  cmd->callback([a, &commands] {
    commands.selected = [a] {
      if (a->octomap.empty() && a->scene.empty()) {
        std::cerr << "error: world export: give --octomap FILE.bt and/or --scene FILE.3Dscene\n";
        return 2;
      }
      const world::World w = world::loadWorld(a->world);
      for (const std::string& f : {a->octomap, a->scene}) {
        const std::string dir = std::filesystem::path(f).parent_path().string();
        if (!f.empty() && !dir.empty()) io::createDirectories(dir);
      }
      if (!a->octomap.empty()) {
        (void)interop::exportOctomap(w, a->octomap, a->resolution_m, a->ground);
        std::cout << "wrote " << a->octomap << "\n";
      }
      if (!a->scene.empty()) {
        interop::saveMrptScene(w, a->scene);
        std::cout << "wrote " << a->scene << "\n";
      }
      return 0;
    };
  });
}

}  // namespace ibis::apps
