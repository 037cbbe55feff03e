#pragma once
// While alive, VTK prints nothing. VTK 9 reports errors both through vtkOutputWindow and
// through vtkLogger straight to stderr, so replacing the output window is not enough; the one
// switch that silences both is vtkObject's global warning display flag, restored afterwards.
// Failures are detected through return values and error codes instead (not thread-safe: the
// flag is global to VTK).
#include <vtkObject.h>

namespace poroheart {

class VtkQuiet {
 public:
  VtkQuiet() : display_(vtkObject::GetGlobalWarningDisplay()) { vtkObject::GlobalWarningDisplayOff(); }
  ~VtkQuiet() { vtkObject::SetGlobalWarningDisplay(display_); }
  VtkQuiet(const VtkQuiet&) = delete;
  VtkQuiet& operator=(const VtkQuiet&) = delete;

 private:
  int display_;
};

}  // namespace poroheart
