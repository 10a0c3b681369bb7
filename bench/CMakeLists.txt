# Benchmarks: they report figures, they are not tests.
add_executable(adarpg-sim-bench sim_bench.cpp)
target_link_libraries(adarpg-sim-bench PRIVATE adarpg_sim adarpg_core Qt6::Core PkgConfig::BULLET nlohmann_json::nlohmann_json)
