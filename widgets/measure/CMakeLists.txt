# The console's measurements (README, "Console measurements"): GUI-thread stalls while an episode
# runs, the time of every event the GUI thread delivers, and the affordance view's frame time.
# The production library stays free of them; this one links Qt Test for its waits on windows.
add_library(adarpg_widgets_measure STATIC
  AffordanceViewBench.h AffordanceViewBench.cpp
  AnnotationDrag.h AnnotationDrag.cpp
  EventLoopProbe.h EventLoopProbe.cpp
  TimedApplication.h TimedApplication.cpp
  ThreadCpuTime.h)
target_link_libraries(adarpg_widgets_measure PUBLIC adarpg_widgets Qt6::Widgets
  PRIVATE Qt6::Test VTK::CommonCore VTK::RenderingCore)
vtk_module_autoinit(TARGETS adarpg_widgets_measure MODULES VTK::CommonCore VTK::RenderingCore)
