// adarpg-sim-bench: physics real-time factor (arm and one object, no rendering) and camera
// frames per second. A benchmark, not a test: it reports, it does not judge.
#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "sim/physics/World.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iostream>

using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

} // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCommandLineParser p;
  p.setApplicationDescription("Physics real-time factor and camera frame rate of the simulator.");
  p.addOptions({{"task", "Task.", "T", "bottle"},
                {"object", "Object file on disk instead of the task's embedded one (e.g. an export).", "FILE"},
                {"sim-seconds", "Simulated seconds of arm motion to time.", "S", "30"},
                {"frames", "Camera frames to time.", "N", "60"}});
  p.addHelpOption();
  p.process(app);
  try {
    adarpg::sim::SceneOptions options;
    options.objectFile = p.value("object").toStdString();
    adarpg::sim::SimScene scene(p.isSet("object") && !p.isSet("task") ? "" : p.value("task").toStdString(), 0, options);
    const std::string task = scene.task();
    auto& arm = scene.arm();
    const adarpg::Pose home = arm.endEffector();

    // Physics: the arm sweeps back and forth under its controller with the object in the
    // world, as during an episode, for the requested simulated time.
    const double simTarget = p.value("sim-seconds").toDouble();
    const double t0 = scene.world().time();
    const auto w0 = Clock::now();
    int k = 0;
    while (scene.world().time() - t0 < simTarget) {
      adarpg::Pose target = home;
      target.position += Eigen::Vector3d(0.08 * std::sin(k * 1.3), 0.1 * std::cos(k * 0.7), -0.08 * (k % 2));
      target.orientation = home.orientation * Eigen::AngleAxisd(0.6 * std::sin(k * 0.9), Eigen::Vector3d::UnitZ());
      arm.moveTo(target, 3.0);
      ++k;
    }
    const double simSeconds = scene.world().time() - t0, wall = seconds(w0, Clock::now());

    // Camera: RGB, metric depth and link ids per frame.
    scene.camera().capture(); // the first frame creates the EGL context and the pipeline
    const int frames = p.value("frames").toInt();
    const auto c0 = Clock::now();
    for (int f = 0; f < frames; ++f) scene.camera().capture();
    const double camWall = seconds(c0, Clock::now());

    nlohmann::json j = {{"task", task},
                        {"object", options.objectFile.empty() ? ":/objects/" + task + ".json" : options.objectFile},
                        {"physics",
                         {{"simulated_s", simSeconds},
                          {"wall_s", wall},
                          {"real_time_factor", simSeconds / wall},
                          {"step_s", adarpg::sim::World::kTimeStep},
                          {"motions", k}}},
                        {"camera",
                         {{"width", 640},
                          {"height", 480},
                          {"frames", frames},
                          {"fps", frames / camWall},
                          {"outputs", "rgb+depth+link ids"}}},
                        {"threads", 1}};
    std::cout << j.dump(2) << std::endl;
    return 0;
  } catch (const adarpg::Error& e) {
    std::cerr << "adarpg-sim-bench: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}
