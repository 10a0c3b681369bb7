# Benchmarks: they report figures, they are not tests.
add_executable(adarpg-sim-bench sim_bench.cpp)
target_link_libraries(adarpg-sim-bench PRIVATE adarpg_sim adarpg_core Qt6::Core PkgConfig::BULLET nlohmann_json::nlohmann_json)

# TorchScript stand-ins of SAM and GroundingDINO (contracts only, no weights) for the
# perception tests and the pre/post-processing benchmark.
add_library(adarpg_toy_torchscript STATIC ToyTorchModels.h ToyTorchModels.cpp)
target_include_directories(adarpg_toy_torchscript PUBLIC ${PROJECT_SOURCE_DIR}) # includes name their library: "core/...", "sim/..."
target_link_libraries(adarpg_toy_torchscript PRIVATE ${TORCH_LIBRARIES})
add_executable(adarpg-torchscript-bench torchscript_bench.cpp)
target_link_libraries(adarpg-torchscript-bench PRIVATE adarpg_core adarpg_toy_torchscript Qt6::Core nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})

# The robot bridge's capture rate, skill-step overhead and stop latency (docs/robot.md).
add_executable(adarpg-robot-bridge-bench robot_bridge_bench.cpp)
target_link_libraries(adarpg-robot-bridge-bench PRIVATE adarpg_sim adarpg_core Qt6::Core PkgConfig::ZMQ nlohmann_json::nlohmann_json)
# The console's emergency stop through the bridge: Esc to the simulated arm at rest (docs/robot.md).
add_executable(adarpg-console-estop-latency console_estop_latency.cpp)
target_link_libraries(adarpg-console-estop-latency PRIVATE adarpg_widgets adarpg_sim adarpg_core Qt6::Widgets Qt6::Test
                      PkgConfig::ZMQ nlohmann_json::nlohmann_json)
# The annotation view's frame time on a large cloud: camera, brush stroke, box handle (docs/annotation.md).
add_executable(adarpg-annotation-view-bench annotation_view_bench.cpp)
target_link_libraries(adarpg-annotation-view-bench PRIVATE adarpg_widgets_measure adarpg_widgets adarpg_affordance adarpg_core Qt6::Widgets Qt6::Test)
