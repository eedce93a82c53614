// Speed of the simulator's parts: depth frames (ray casts against the default world's mesh),
// physics + control steps, and a short closed-loop mission (real-time factor).
//   build-sim/bin/sim_sensors_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "riskplan/maps/world_file.h"
#include "riskplan/sim/collision_scene.h"
#include "riskplan/sim/controller.h"
#include "riskplan/sim/mission.h"
#include "riskplan/sim/quadrotor.h"
#include "riskplan/sim/sensors.h"
#include "riskplan/sim/world_adapter.h"

namespace riskplan::sim {
namespace {

std::unique_ptr<CollisionScene> DefaultScene() {
  maps::World world;
  std::string error;
  if (!maps::LoadBuiltinWorld("default", &world, &error)) return nullptr;
  return CollisionScene::Create(ObstaclesFromWorld(world), {}, &error);
}

// A 64 x 48 frame from eight poses along the street (2.5 m up, turning through all headings):
// a mix of near walls, far walls, ground and sky.
void BM_DepthFrameDefaultWorld(benchmark::State& state) {
  auto scene = DefaultScene();
  DepthCameraOptions o;
  o.width_in_pixels = static_cast<int>(state.range(0));
  o.height_in_pixels = static_cast<int>(state.range(0)) * 3 / 4;
  DepthCamera camera(o);
  DepthFrame frame;
  int k = 0;
  std::int64_t hits = 0;
  for (auto _ : state) {
    const double yaw = 0.25 * M_PI * (k % 8);
    const Eigen::Vector3d p(10.0 + 7.0 * (k % 8), 20.0, 2.5);
    camera.Capture(*scene, p, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
                   0.0, &frame);
    hits += frame.CountStatus(PixelStatus::kHit);
    benchmark::DoNotOptimize(frame.range_in_meters.data());
    ++k;
  }
  const double rays = static_cast<double>(state.iterations()) * camera.NumPixels();
  state.counters["rays/s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
  state.counters["hit_fraction"] = hits / rays;
}
BENCHMARK(BM_DepthFrameDefaultWorld)->Arg(64)->Arg(160)->Unit(benchmark::kMicrosecond);

// One 240 Hz step of controller + motors + Bullet + distance sensor, hovering in the default world.
void BM_PhysicsAndControlStep(benchmark::State& state) {
  auto scene = DefaultScene();
  const QuadrotorOptions vehicle = QuadrotorOptions::Iris();
  Quadrotor quad(scene.get(), vehicle, {}, {40, 20, 2.5}, 0.0);
  CascadedController controller(ControllerOptions{}, vehicle);
  Setpoint sp;
  sp.position_in_meters = {40, 20, 2.5};
  const double dt = 1.0 / 240;
  for (auto _ : state) {
    quad.SetThrustCommands(controller.Update(quad.state(), sp, dt));
    quad.Step(dt);
    benchmark::DoNotOptimize(HullDistanceInMeters(*scene, quad.state().position_in_meters, 0.3));
    benchmark::DoNotOptimize(quad.InContact());
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsAndControlStep);

// A 3-goal smooth/staged mission in the default world with the default camera: the real-time
// factor on this thread's CPU time, and the split.
void BM_MissionDefaultWorld(benchmark::State& state) {
  maps::World world;
  std::string error;
  maps::LoadBuiltinWorld("default", &world, &error);
  MissionOptions o;
  o.num_goals = 3;
  MissionSummary s;
  for (auto _ : state) {
    auto mission = Mission::Create(world, o, &error);
    s = mission->Run(nullptr, {});
  }
  state.counters["sim_s"] = s.simulated_time_in_seconds;
  state.counters["rtf_cpu"] = s.cpu_real_time_factor;
  state.counters["rtf_wall"] = s.real_time_factor;
  const double total = s.time_split.Total();
  state.counters["physics_%"] = 100 * s.time_split.physics / total;
  state.counters["rays_%"] = 100 * s.time_split.ray_casting / total;
  state.counters["map_%"] = 100 * s.time_split.map_update / total;
  state.counters["plan_%"] = 100 * s.time_split.planning / total;
}
BENCHMARK(BM_MissionDefaultWorld)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace riskplan::sim

BENCHMARK_MAIN();
