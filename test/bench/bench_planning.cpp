// Planning on the paper world (maps/paper.yaml, footprint 1.3 x 0.85 m: disc radius 0.777 m):
//  - BM_ExactOptimum_Paper: the exact shortest path (visibility graph, target < 10 ms), including
//    the obstacle inflation; BM_ExactOptimum_Random: a 30 x 20 m world with 8 boxes, 6 cylinders;
//    BM_ExactOptimum_Field1000: test/data/worlds/field1000.yaml (target <= 1 s).
//  - BM_TimeToGap/<planner>/<per mille>: OMPL's solve() time until its best path is within 5 %
//    (50) or 1 % (10) of the exact optimum (cost threshold, no simplification), one solve per
//    repetition, manual time = solve() time; "failed" counts runs that missed it within 10 s.
// Run: bench_planning --benchmark_repetitions=15 --benchmark_report_aggregates_only=true
//      (the medians are the numbers to quote).
#include <benchmark/benchmark.h>

#include <string>

#include "ibis/core/rng.h"
#include "ibis/planning/ompl_planner.h"
#include "ibis/planning/visibility_graph.h"
#include "ibis/world/world.h"

namespace {

using namespace ibis;

const std::string kSrc = IBIS_SOURCE_DIR;

const world::World& paperWorld() {
  static const world::World w = world::loadWorld(kSrc + "/maps/paper.yaml");
  return w;
}

double radius() { return planning::footprintRadius(Footprint{}); }

void BM_ExactOptimum_Paper(benchmark::State& state) {
  const world::World& w = paperWorld();
  double len = 0.0;
  for (auto _ : state) {
    const auto p = planning::exactShortestPath(w, w.start.position(), w.goal_m, radius());
    if (!p) state.SkipWithError("no path");
    len = p ? p->length_m : 0.0;
    benchmark::DoNotOptimize(len);
  }
  state.counters["length_m"] = len;
}
BENCHMARK(BM_ExactOptimum_Paper)->Unit(benchmark::kMicrosecond);

// The 1,000-obstacle field (200 x 200 m, start (0, 0), goal (60, 40)): the lazy search builds the
// tangents of the circles it reaches and tests only the edges it pops (target <= 1 s).
void BM_ExactOptimum_Field1000(benchmark::State& state) {
  static const world::World w = world::loadWorld(kSrc + "/test/data/worlds/field1000.yaml");
  double len = 0.0, segments = 0.0, tangents = 0.0;
  for (auto _ : state) {
    const auto p = planning::exactShortestPath(w, w.start.position(), w.goal_m, radius());
    if (!p) state.SkipWithError("no path");
    len = p ? p->length_m : 0.0;
    segments = p ? static_cast<double>(p->segments_checked) : 0.0;
    tangents = p ? static_cast<double>(p->tangents) : 0.0;
    benchmark::DoNotOptimize(len);
  }
  state.counters["length_m"] = len;
  state.counters["segments_checked"] = segments;
  state.counters["tangents_built"] = tangents;
}
BENCHMARK(BM_ExactOptimum_Field1000)->Unit(benchmark::kMillisecond);

world::World randomWorld() {
  Rng rng(1);
  world::World w;
  w.bounds = {-15.0, 15.0, -10.0, 10.0};
  const Vec2 s(-13.0, 0.0), g(13.0, 0.0);
  while (w.boxes.size() < 8) {
    world::Box b;
    b.centre_m = {rng.uniform(-10.0, 10.0), rng.uniform(-7.0, 7.0)};
    b.size_m = {rng.uniform(0.4, 3.0), rng.uniform(0.4, 2.0)};
    b.yaw_rad = rng.uniform(-kPi, kPi);
    if ((b.centre_m - s).norm() < 4.0 || (b.centre_m - g).norm() < 4.0) continue;
    w.boxes.push_back(b);
  }
  while (w.cylinders.size() < 6) {
    world::Cylinder c;
    c.centre_m = {rng.uniform(-10.0, 10.0), rng.uniform(-7.0, 7.0)};
    c.radius_m = rng.uniform(0.2, 1.0);
    if ((c.centre_m - s).norm() < 3.0 || (c.centre_m - g).norm() < 3.0) continue;
    w.cylinders.push_back(c);
  }
  w.start = {s.x(), s.y(), 0.0};
  w.goal_m = g;
  return w;
}

void BM_ExactOptimum_Random(benchmark::State& state) {
  const world::World w = randomWorld();
  double len = 0.0;
  for (auto _ : state) {
    const auto p = planning::exactShortestPath(w, w.start.position(), w.goal_m, radius());
    len = p ? p->length_m : -1.0;
    benchmark::DoNotOptimize(len);
  }
  state.counters["length_m"] = len;
}
BENCHMARK(BM_ExactOptimum_Random)->Unit(benchmark::kMicrosecond);

void BM_TimeToGap(benchmark::State& state, const std::string& planner) {
  const world::World& w = paperWorld();
  const planning::InflatedObstacles obs(w, radius(), Footprint{}.height_m);
  const auto opt = planning::exactShortestPath(obs, w.start.position(), w.goal_m);
  if (!opt) {
    state.SkipWithError("no optimum");
    return;
  }
  const double tol = state.range(0) / 1000.0;
  planning::PlannerOptions po;
  po.planner = planner;
  po.time_s = 10.0;
  po.cost_threshold_m = (1.0 + tol) * opt->length_m;
  po.simplify = false;
  po.interpolate = false;
  int failed = 0;
  for (auto _ : state) {
    const planning::PlanResult r = planning::planOmpl(obs, w.start.position(), w.goal_m, po);
    const bool ok = r.solved && r.raw_length_m <= *po.cost_threshold_m + 1e-9;
    if (!ok) ++failed;
    state.SetIterationTime(r.time_s);
  }
  state.counters["failed"] = failed;
}

void registerPlanners() {
  for (const std::string& name : planning::omplPlannerNames()) {
    benchmark::RegisterBenchmark(("BM_TimeToGap/" + name).c_str(), BM_TimeToGap, name)
        ->Arg(50)
        ->Arg(10)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  registerPlanners();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
