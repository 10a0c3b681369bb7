add_executable(adarpg adarpg_main.cpp CommandLine.h EpisodeCommand.h EpisodeCommand.cpp SimCheckCommand.h SimCheckCommand.cpp ObjectCommand.h ObjectCommand.cpp
  PerceptionEvalCommand.h PerceptionEvalCommand.cpp
  AffordanceCommand.h AffordanceCommand.cpp AffordanceEvalCommand.cpp AnnotateCommand.h AnnotateCommand.cpp LossPlot.h LossPlot.cpp
  ReplayCommand.h ReplayCommand.cpp PerceiveCommand.h PerceiveCommand.cpp RobotServerCommand.h RobotServerCommand.cpp RobotOptions.h RobotOptions.cpp BenchCommand.h BenchCommand.cpp BenchObjects.h BenchObjects.cpp BenchReport.h BenchReport.cpp OpenMpWaitPolicy.h OpenMpWaitPolicy.cpp)
target_link_libraries(adarpg PRIVATE adarpg_sim adarpg_core adarpg_affordance Qt6::Core Qt6::Gui nlohmann_json::nlohmann_json
  opencv_core opencv_imgcodecs)

# `adarpg --version` prints the project version of the top-level CMakeLists.txt.
target_compile_definitions(adarpg PRIVATE ADARPG_VERSION="${PROJECT_VERSION}")

install(TARGETS adarpg RUNTIME DESTINATION bin)
if(TARGET adarpg_widgets)
  add_executable(adarpg-console console_main.cpp ConsoleLaunch.h ConsoleLaunch.cpp)
  # adarpg_widgets_measure: --report-timing and --bench-affordance-view.
  target_link_libraries(adarpg-console PRIVATE adarpg_widgets adarpg_widgets_measure adarpg_sim adarpg_core Qt6::Widgets)
  target_compile_definitions(adarpg-console PRIVATE ADARPG_VERSION="${PROJECT_VERSION}")
  install(TARGETS adarpg-console RUNTIME DESTINATION bin)
  install(FILES ${CMAKE_SOURCE_DIR}/resources/adarpg-console.desktop DESTINATION share/applications)
  install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/adarpg-console.svg DESTINATION share/icons/hicolor/scalable/apps)
endif()
