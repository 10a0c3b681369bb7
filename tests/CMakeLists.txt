# adarpg_add_test(NAME SOURCES ... LIBS ... [LABELS ...] [ENV ...] [SERIAL])
# SERIAL: run alone (a suite whose limits are measured in wall time).
# Tier 1 (logic) and tier 2 (widgets, offscreen) run everywhere; tier 3 (GL) is labelled "gl".
function(adarpg_add_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}) # "tests/..." helpers
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}"
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ADARPG_SOURCE_DIR=${CMAKE_SOURCE_DIR};${T_ENV}"
    TIMEOUT 600)
  if(T_SERIAL)
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

adarpg_add_test(test_policy_sandbox SOURCES test_policy_sandbox.cpp LIBS adarpg_core)
adarpg_add_test(test_offscreen_renderer SOURCES test_offscreen_renderer.cpp LIBS adarpg_sim)
adarpg_add_test(test_bottle_mechanism SOURCES test_bottle_mechanism.cpp LIBS adarpg_sim)
adarpg_add_test(test_coffee_mechanism SOURCES test_coffee_mechanism.cpp LIBS adarpg_sim)
adarpg_add_test(test_sim_arm SOURCES test_sim_arm.cpp LIBS adarpg_sim PkgConfig::BULLET)
adarpg_add_test(test_geometry SOURCES test_geometry.cpp LIBS adarpg_core)
adarpg_add_test(test_grasp_choice SOURCES test_grasp_choice.cpp LIBS adarpg_core)
adarpg_add_test(test_part_scoring SOURCES test_part_scoring.cpp LIBS adarpg_core)
adarpg_add_test(test_mount_surface SOURCES test_mount_surface.cpp LIBS adarpg_core)
adarpg_add_test(test_skill_recovery SOURCES test_skill_recovery.cpp LIBS adarpg_core)
adarpg_add_test(test_episode SOURCES test_episode.cpp LIBS adarpg_sim)
adarpg_add_test(test_sim_tasks SOURCES test_sim_tasks.cpp LIBS adarpg_sim)
adarpg_add_test(test_episode_record SOURCES test_episode_record.cpp LIBS adarpg_sim Qt6::Gui)
adarpg_add_test(test_bench SOURCES test_bench.cpp LIBS adarpg_core)
adarpg_add_test(test_console SOURCES test_console.cpp ConsoleFixture.h LIBS adarpg_widgets adarpg_sim)
adarpg_add_test(test_console_settings SOURCES test_console_settings.cpp ConsoleFixture.h LIBS adarpg_widgets adarpg_sim)
adarpg_add_test(test_console_stepping SOURCES test_console_stepping.cpp ConsoleFixture.h LIBS adarpg_widgets adarpg_sim)
add_dependencies(test_console adarpg-console) # its launch test starts the console binary beside it
adarpg_add_test(test_console_workspaces SOURCES test_console_workspaces.cpp ConsoleFixture.h LIBS adarpg_widgets adarpg_sim
                ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_console_workspaces adarpg-console adarpg) # launches the console; compares with the command line
# Tier 3: the window with live GL views; needs an X display (scripts/test.sh runs ctest under
# xvfb-run) and exits with 77, reported as skipped, without one.
adarpg_add_test(test_console_gl SOURCES test_console_gl.cpp LIBS adarpg_widgets adarpg_sim
                LABELS gl ENV "QT_QPA_PLATFORM=xcb" SERIAL) # its window-timing checks fail beside other suites
set_tests_properties(test_console_gl PROPERTIES SKIP_RETURN_CODE 77)
add_dependencies(test_console_gl adarpg-console) # it starts the console binary beside it
adarpg_add_test(test_camera_depth SOURCES test_camera_depth.cpp LIBS adarpg_widgets)
adarpg_add_test(test_camera_overlay SOURCES test_camera_overlay.cpp LIBS adarpg_widgets)
adarpg_add_test(test_training_dialog SOURCES test_training_dialog.cpp LIBS adarpg_widgets adarpg_affordance)
adarpg_add_test(test_benchmark_panel SOURCES test_benchmark_panel.cpp LIBS adarpg_widgets)
add_dependencies(test_benchmark_panel adarpg) # Run benchmark starts the adarpg binary beside the test
adarpg_add_test(test_stage_rerun SOURCES test_stage_rerun.cpp LIBS adarpg_widgets)
adarpg_add_test(test_translations SOURCES test_translations.cpp LIBS adarpg_widgets)

# Reasoning and the policy runtime. The language-model tests talk only to a loopback server
# they start themselves (127.0.0.1, port 0).
find_package(Qt6 REQUIRED COMPONENTS Network)
add_library(adarpg_loopback_llm STATIC LoopbackLlmServer.h LoopbackLlmServer.cpp)
target_link_libraries(adarpg_loopback_llm PUBLIC Qt6::Core Qt6::Network PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(adarpg_loopback_llm PUBLIC ${PROJECT_SOURCE_DIR})
adarpg_add_test(test_openai_client SOURCES test_openai_client.cpp
                LIBS adarpg_core adarpg_loopback_llm Qt6::Network nlohmann_json::nlohmann_json)
adarpg_add_test(test_hostile_policies SOURCES test_hostile_policies.cpp LIBS adarpg_core SERIAL)
adarpg_add_test(test_offline_reasoner SOURCES test_offline_reasoner.cpp LIBS adarpg_core)
adarpg_add_test(test_novel_objects SOURCES test_novel_objects.cpp LIBS adarpg_core)
adarpg_add_test(test_openai_episode SOURCES test_openai_episode.cpp
                LIBS adarpg_sim adarpg_core adarpg_loopback_llm nlohmann_json::nlohmann_json)
adarpg_add_test(test_policy_stepping SOURCES test_policy_stepping.cpp LIBS adarpg_core)
adarpg_add_test(test_skill_api SOURCES test_skill_api.cpp LIBS adarpg_core)
adarpg_add_test(test_object_files SOURCES test_object_files.cpp LIBS adarpg_sim PkgConfig::BULLET)
adarpg_add_test(test_urdf_objects SOURCES test_urdf_objects.cpp LIBS adarpg_sim PkgConfig::BULLET)
adarpg_add_test(test_small_parts SOURCES test_small_parts.cpp LIBS adarpg_sim)
adarpg_add_test(test_door_regrip SOURCES test_door_regrip.cpp LIBS adarpg_sim)
adarpg_add_test(test_sidecar_objects SOURCES test_sidecar_objects.cpp LIBS adarpg_sim PkgConfig::BULLET)
adarpg_add_test(test_object_materials SOURCES test_object_materials.cpp LIBS adarpg_sim Qt6::Gui PkgConfig::BULLET)
adarpg_add_test(test_cli SOURCES test_cli.cpp LIBS Qt6::Core ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_cli adarpg)
adarpg_add_test(test_policy_input SOURCES test_policy_input.cpp LIBS Qt6::Core
                ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>" "QTEST_FUNCTION_TIMEOUT=900000" SERIAL)
add_dependencies(test_policy_input adarpg)
set_tests_properties(test_policy_input PROPERTIES TIMEOUT 1500) # seven episodes through the binary
# The command reference it compares with `adarpg --help`, and the version `--version` must print.
target_compile_definitions(test_cli PRIVATE ADARPG_SOURCE_TREE="${CMAKE_SOURCE_DIR}"
                                            ADARPG_PROJECT_VERSION="${PROJECT_VERSION}")
adarpg_add_test(test_embedded_perception SOURCES test_embedded_perception.cpp LIBS adarpg_sim)
adarpg_add_test(test_embedded_parts SOURCES test_embedded_parts.cpp LIBS adarpg_sim)
adarpg_add_test(test_http_perception SOURCES test_http_perception.cpp
                LIBS adarpg_core adarpg_loopback_llm Qt6::Gui nlohmann_json::nlohmann_json)
# The TorchScript backends against stand-in modules built by the test (bench/ToyTorchModels).
adarpg_add_test(test_torchscript_perception SOURCES test_torchscript_perception.cpp
                LIBS adarpg_core adarpg_toy_torchscript)
adarpg_add_test(test_affordance SOURCES test_affordance.cpp LIBS adarpg_affordance adarpg_core)
adarpg_add_test(test_part_annotation SOURCES test_part_annotation.cpp LIBS adarpg_affordance adarpg_core)
adarpg_add_test(test_affordance_training SOURCES test_affordance_training.cpp LIBS adarpg_affordance adarpg_core)
adarpg_add_test(test_set_abstraction SOURCES test_set_abstraction.cpp LIBS adarpg_affordance ${TORCH_LIBRARIES})
# Hostile files and replies (special files, oversized, truncated, nested too deep), through
# the readers and the real binary; the HTTP cases use the loopback server.
adarpg_add_test(test_hostile_files SOURCES test_hostile_files.cpp
                LIBS adarpg_sim adarpg_core adarpg_affordance adarpg_loopback_llm Qt6::Gui nlohmann_json::nlohmann_json
                ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_hostile_files adarpg)
# The robot bridge: the real `adarpg robot-server` on free loopback ports, and test doubles.
adarpg_add_test(test_robot_bridge SOURCES test_robot_bridge.cpp
                LIBS adarpg_core PkgConfig::ZMQ nlohmann_json::nlohmann_json ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_robot_bridge adarpg)
# The robot's self-mask drawn from the joints against the simulator behind the bridge (EGL).
adarpg_add_test(test_robot_self_mask SOURCES test_robot_self_mask.cpp
                LIBS adarpg_sim nlohmann_json::nlohmann_json ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_robot_self_mask adarpg)
adarpg_add_test(test_frame_folder SOURCES test_frame_folder.cpp LIBS adarpg_sim opencv_core opencv_imgcodecs)
adarpg_add_test(test_perceive SOURCES test_perceive.cpp LIBS adarpg_sim ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_perceive adarpg)

# Every relative link of the README, the changelog and docs/ resolves (no build needed).
find_program(ADARPG_PYTHON3 python3)
if(ADARPG_PYTHON3)
  add_test(NAME doc_links COMMAND ${ADARPG_PYTHON3} ${CMAKE_SOURCE_DIR}/scripts/check-doc-links.py ${CMAKE_SOURCE_DIR})
endif()

# The robot-side reference server in Python (robot-server/) with its stand-in driver; the system
# interpreter, whose python3-zmq scripts/install-deps.sh installs.
find_program(ADARPG_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
adarpg_add_test(test_python_robot_server SOURCES test_python_robot_server.cpp
                LIBS adarpg_core ENV "ADARPG_PYTHON_ZMQ=${ADARPG_SYSTEM_PYTHON3}")
target_compile_definitions(test_python_robot_server PRIVATE ADARPG_SOURCE_TREE="${CMAKE_SOURCE_DIR}")
add_test(NAME test_robot_server_calibration
         COMMAND ${ADARPG_SYSTEM_PYTHON3} -m unittest discover -s ${CMAKE_SOURCE_DIR}/robot-server/tests -t ${CMAKE_SOURCE_DIR}/robot-server)
adarpg_add_test(test_console_robot SOURCES test_console_robot.cpp LIBS adarpg_widgets adarpg_sim
                ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_console_robot adarpg)
# Annotation by a person: the session, part sets, URDF links, the command line (logic tier).
adarpg_add_test(test_annotation SOURCES test_annotation.cpp AnnotationClouds.h LIBS adarpg_sim adarpg_affordance
                ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_annotation adarpg)
adarpg_add_test(test_box_geometry SOURCES test_box_geometry.cpp LIBS adarpg_affordance)
adarpg_add_test(test_annotation_workbench SOURCES test_annotation_workbench.cpp AnnotationClouds.h
                LIBS adarpg_widgets adarpg_affordance ENV "ADARPG_BIN=$<TARGET_FILE:adarpg>")
add_dependencies(test_annotation_workbench adarpg)
# Tier 3: the workbench's box widget with a live GL view, under Xvfb; 77 (skipped) without a display.
adarpg_add_test(test_annotation_gl SOURCES test_annotation_gl.cpp AnnotationClouds.h
                LIBS adarpg_widgets_measure adarpg_widgets adarpg_affordance LABELS gl ENV "QT_QPA_PLATFORM=xcb")
set_tests_properties(test_annotation_gl PROPERTIES SKIP_RETURN_CODE 77)
