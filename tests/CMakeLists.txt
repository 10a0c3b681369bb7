# adarpg_add_test(NAME SOURCES ... LIBS ... [LABELS ...] [ENV ...])
# Tier 1 (logic) and tier 2 (widgets, offscreen) run everywhere; tier 3 (GL) is labelled "gl".
function(adarpg_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}"
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ADARPG_SOURCE_DIR=${CMAKE_SOURCE_DIR};${T_ENV}"
    TIMEOUT 600)
endfunction()

adarpg_add_test(test_policy_sandbox SOURCES test_policy_sandbox.cpp LIBS adarpg_core)
adarpg_add_test(test_offscreen_renderer SOURCES test_offscreen_renderer.cpp LIBS adarpg_sim)
adarpg_add_test(test_bottle_mechanism SOURCES test_bottle_mechanism.cpp LIBS adarpg_sim)
adarpg_add_test(test_sim_arm SOURCES test_sim_arm.cpp LIBS adarpg_sim PkgConfig::BULLET)
adarpg_add_test(test_geometry SOURCES test_geometry.cpp LIBS adarpg_core)
adarpg_add_test(test_episode SOURCES test_episode.cpp LIBS adarpg_sim)
adarpg_add_test(test_console SOURCES test_console.cpp LIBS adarpg_widgets adarpg_sim)
adarpg_add_test(test_translations SOURCES test_translations.cpp LIBS adarpg_widgets)
