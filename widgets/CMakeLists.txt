# The operator console's views and panels. Widgets see only core's interfaces; the app
# hands in the simulator through an Environment factory.
add_library(adarpg_widgets STATIC
  SettingsKeys.h
  EpisodeWorker.h EpisodeWorker.cpp
  EpisodeSession.h EpisodeSession.cpp
  CameraView.h CameraView.cpp
  PythonHighlighter.h PythonHighlighter.cpp
  PolicyEditor.h PolicyEditor.cpp
  DescriptionPanel.h DescriptionPanel.cpp
  PolicyPanel.h PolicyPanel.cpp
  StageListPanel.h StageListPanel.cpp
  SkillCallsPanel.h SkillCallsPanel.cpp
  LogPanel.h LogPanel.cpp
  EpisodeToolBar.h EpisodeToolBar.cpp
  EpisodeStatusBar.h EpisodeStatusBar.cpp
  MainWindow.h MainWindow.cpp
)
target_include_directories(adarpg_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adarpg_widgets PUBLIC adarpg_core Qt6::Widgets)

# English is the source language; Simplified Chinese ships as an embedded .qm (":/i18n").
qt_add_translations(adarpg_widgets
  TS_FILES ${CMAKE_SOURCE_DIR}/translations/adarpg_zh_CN.ts
  SOURCES ${CMAKE_SOURCE_DIR}/app/console_main.cpp)
