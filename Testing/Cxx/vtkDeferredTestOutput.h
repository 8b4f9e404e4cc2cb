// What a test asks of VTK's messages and of GL itself: an output window that
// counts the errors and warnings VTK prints (each is also shown), and the
// GL errors pending in a window's context (asked from GL: VTK's own checks
// are compiled out in Release builds).
#ifndef vtkDeferredTestOutput_h
#define vtkDeferredTestOutput_h

#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"

#include <cstdio>
#include <string>
#include <vector>

namespace vtkDeferredTest
{
class CountingOutputWindow : public vtkOutputWindow
{
public:
  static CountingOutputWindow* New()
  {
    auto* window = new CountingOutputWindow;
    window->InitializeObjectBase();
    return window;
  }
  vtkTypeMacro(CountingOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override { this->Count(text, this->Errors); }
  void DisplayWarningText(const char* text) override { this->Count(text, this->Warnings); }
  void DisplayGenericWarningText(const char* text) override { this->Count(text, this->Warnings); }
  void DisplayText(const char*) override {}
  void Clear()
  {
    this->Errors = this->Warnings = 0;
    this->Last.clear();
    this->All.clear();
  }
  /// How many of the messages since Clear() contain `text`.
  int Count(const std::string& text) const
  {
    int n = 0;
    for (const std::string& message : this->All)
    {
      n += message.find(text) != std::string::npos ? 1 : 0;
    }
    return n;
  }
  int Errors = 0;
  int Warnings = 0;
  std::string Last;
  std::vector<std::string> All;

private:
  void Count(const char* text, int& counter)
  {
    // vtkLODActor's own deprecation noise is VTK's, not the module's.
    if (text && *text && std::string(text).find("deprecated") == std::string::npos)
    {
      ++counter;
      this->Last = text;
      this->All.emplace_back(text);
      std::printf("MESSAGE: %s\n", text);
    }
  }
};

/// Makes `output` VTK's output window for its lifetime, then puts back the
/// one before.
class ScopedOutputWindow
{
public:
  explicit ScopedOutputWindow(vtkOutputWindow* output)
    : Previous(vtkOutputWindow::GetInstance())
  {
    vtkOutputWindow::SetInstance(output);
  }
  ~ScopedOutputWindow() { vtkOutputWindow::SetInstance(this->Previous); }
  ScopedOutputWindow(const ScopedOutputWindow&) = delete;
  ScopedOutputWindow& operator=(const ScopedOutputWindow&) = delete;

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
};

/// GL errors pending in the window's context (cleared by asking).
inline int GLErrors(vtkRenderWindow* window)
{
  window->MakeCurrent();
  int errors = 0;
  while (glGetError() != GL_NO_ERROR && errors < 100)
  {
    ++errors;
  }
  return errors;
}
}

#endif
