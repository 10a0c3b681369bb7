# The operator console's views and panels. Widgets see only core's interfaces; the app
# hands in the simulator through an Environment factory.
add_library(adarpg_widgets STATIC
  SettingsKeys.h
  EpisodeWorker.h EpisodeWorker.cpp
  EpisodeSession.h EpisodeSession.cpp
  DepthColouring.h DepthColouring.cpp
  RecordView.h RecordView.cpp
  CameraView.h CameraView.cpp
  CameraPanel.h CameraPanel.cpp
  PythonHighlighter.h PythonHighlighter.cpp
  PolicyEditor.h PolicyEditor.cpp
  DescriptionPanel.h DescriptionPanel.cpp
  PolicyPanel.h PolicyPanel.cpp
  StageListPanel.h StageListPanel.cpp
  SkillCallsPanel.h SkillCallsPanel.cpp
  LogPanel.h LogPanel.cpp
  EpisodeToolBar.h EpisodeToolBar.cpp
  EpisodeStatusBar.h EpisodeStatusBar.cpp
  VtkView.h VtkView.cpp
  AffordanceView.h AffordanceView.cpp
  StatusLine.h StatusLine.cpp
  SceneView.h SceneView.cpp
  AffordanceViewBench.h AffordanceViewBench.cpp
  ReasoningPanel.h ReasoningPanel.cpp
  TimelinePanel.h TimelinePanel.cpp
  EpisodeMoment.h EpisodeMoment.cpp
  LanguageMenu.h LanguageMenu.cpp
  ShortcutsDialog.h ShortcutsDialog.cpp
  StageRerun.h StageRerun.cpp
  RerunReaction.h RerunReaction.cpp
  WindowScreenshot.h WindowScreenshot.cpp
  RecordFolderReaction.h RecordFolderReaction.cpp
  ConsoleSettings.h ConsoleSettings.cpp
  SettingsDialog.h SettingsDialog.cpp
  SettingsReaction.h SettingsReaction.cpp
  EventLoopProbe.h EventLoopProbe.cpp
  ThreadPriority.h ThreadPriority.cpp
  TimedApplication.h TimedApplication.cpp
  ThreadCpuTime.h
  BenchmarkPanel.h BenchmarkPanel.cpp
  BenchmarkReaction.h BenchmarkReaction.cpp
  BenchmarkRunJob.h BenchmarkRunJob.cpp
  BenchmarkRunDialog.h BenchmarkRunDialog.cpp
  LossChart.h LossChart.cpp
  AffordanceTrainingJob.h AffordanceTrainingJob.cpp
  AffordanceTrainingDialog.h AffordanceTrainingDialog.cpp
  MainWindow.h MainWindow.cpp
  ConsoleIcons.h ConsoleIcons.cpp
  ChoiceCombo.h ChoiceCombo.cpp
  NewEpisodeDialog.h NewEpisodeDialog.cpp
  NewEpisodeReaction.h NewEpisodeReaction.cpp
)
# The annotation workbench: a part cloud, its box and surface, the brush, the part set.
target_sources(adarpg_widgets PRIVATE
  annotate/AnnotationCamera.h
  annotate/AnnotationDocument.h annotate/AnnotationDocument.cpp
  annotate/AnnotationView.h annotate/AnnotationView.cpp
  annotate/AnnotationWorkbench.h annotate/AnnotationWorkbench.cpp
)
target_include_directories(adarpg_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Qt6 REQUIRED COMPONENTS OpenGL OpenGLWidgets Test Concurrent Charts)
# The 3D views draw through VTK's generic OpenGL window into a framebuffer object on a render thread; VTK's own Qt
# module (Qt 5) is never linked. The modules are found, by name, in the top-level CMakeLists.
set(ADARPG_WIDGETS_VTK VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::FiltersCore
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingUI
  VTK::RenderingAnnotation VTK::RenderingFreeType VTK::InteractionStyle)
# adarpg_affordance: the console trains the part affordance model as 'adarpg affordance train' does.
target_link_libraries(adarpg_widgets PUBLIC adarpg_core Qt6::Widgets Qt6::OpenGLWidgets PRIVATE adarpg_affordance Qt6::Test Qt6::Concurrent Qt6::Charts ${ADARPG_WIDGETS_VTK}
  opencv_core opencv_imgproc) # the depth colour map; only these modules: highgui links Qt 5
vtk_module_autoinit(TARGETS adarpg_widgets MODULES ${ADARPG_WIDGETS_VTK})

# The window's and the toolbar's icons (":/icons"), drawn for this console as SVG.
file(GLOB ADARPG_ICON_FILES ${CMAKE_SOURCE_DIR}/resources/icons/*.svg)
qt_add_resources(adarpg_widgets "adarpg_icons" PREFIX "/" BASE ${CMAKE_SOURCE_DIR}/resources FILES ${ADARPG_ICON_FILES})

# English is the source language; Simplified Chinese ships as an embedded .qm (":/i18n").
# lupdate scans exactly SOURCES when it is given: every widget source and the console's main().
file(GLOB ADARPG_TRANSLATED_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
qt_add_translations(adarpg_widgets
  TS_FILES ${CMAKE_SOURCE_DIR}/translations/adarpg_zh_CN.ts
  SOURCES ${ADARPG_TRANSLATED_SOURCES} ${CMAKE_SOURCE_DIR}/app/console_main.cpp)
