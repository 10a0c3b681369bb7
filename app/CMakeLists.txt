add_executable(adarpg adarpg_main.cpp CommandLine.h EpisodeCommand.h EpisodeCommand.cpp SimCheckCommand.h SimCheckCommand.cpp)
target_link_libraries(adarpg PRIVATE adarpg_sim adarpg_core Qt6::Core nlohmann_json::nlohmann_json)

install(TARGETS adarpg RUNTIME DESTINATION bin)
if(TARGET adarpg_widgets)
  add_executable(adarpg-console console_main.cpp)
  target_link_libraries(adarpg-console PRIVATE adarpg_widgets adarpg_sim adarpg_core Qt6::Widgets)
  install(TARGETS adarpg-console RUNTIME DESTINATION bin)
endif()
