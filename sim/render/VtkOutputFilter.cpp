#include "sim/render/VtkOutputFilter.h"

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <cstring>
#include <iostream>
#include <mutex>

namespace adarpg::sim {
namespace {

// Debian's VTK tries GLEW through GLX on every render with an external EGL context; the
// message is harmless, so it is dropped while everything else still reaches stderr.
bool isGlewNoise(const char* text) { return text && std::strstr(text, "GLEW could not be initialized"); }

class FilteredOutputWindow : public vtkOutputWindow {
public:
  static FilteredOutputWindow* New();
  vtkTypeMacro(FilteredOutputWindow, vtkOutputWindow)

      void DisplayText(const char* text) override {
    if (!text || isGlewNoise(text)) return;
    std::cerr << text;
    const std::size_t n = std::strlen(text);
    if (n == 0 || text[n - 1] != '\n') std::cerr << '\n';
    std::cerr.flush();
  }

protected:
  FilteredOutputWindow() = default;
};
vtkStandardNewMacro(FilteredOutputWindow);

} // namespace

// Only the stock window is replaced: an application that installed its own keeps it.
void installOutputFilter() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::strcmp(vtkOutputWindow::GetInstance()->GetClassName(), "vtkOutputWindow") != 0) return;
    auto w = vtkSmartPointer<FilteredOutputWindow>::New();
    vtkOutputWindow::SetInstance(w);
  });
}

void onWindowError(vtkObject*, unsigned long, void*, void* callData) {
  const auto* text = static_cast<const char*>(callData);
  if (!text || isGlewNoise(text)) return;
  vtkOutputWindow::GetInstance()->DisplayErrorText(text);
}

} // namespace adarpg::sim
