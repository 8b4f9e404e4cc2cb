// What a test asks of VTK's messages and of GL itself: an output window that
// counts the errors and warnings VTK prints (each is also shown), and every
// GL error a window's context makes (asked from GL: VTK's own checks are
// compiled out in Release builds, and VTK drains errors in places).
#ifndef vtkDeferredTestOutput_h
#define vtkDeferredTestOutput_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDeferredCompatibility.h" // GL loader
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>
#if defined(__GLIBC__)
#include <execinfo.h>
#endif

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

#if defined(GLAPIENTRY)
#define VTKDEFERRED_TEST_GL_CALLBACK GLAPIENTRY
#elif defined(GLAD_API_PTR)
#define VTKDEFERRED_TEST_GL_CALLBACK GLAD_API_PTR
#else
#define VTKDEFERRED_TEST_GL_CALLBACK
#endif

/// Every GL error a window's context makes while the watch lives, however
/// it is drained afterwards: VTK 9.1's vtkOpenGLRenderWindow::ReadPixels()
/// drains glGetError() before it reads, so a check after a capture sees
/// none. Errors come from KHR_debug's callback where the context gives debug
/// output (Mesa does: each error as it is made), else from glGetError() at
/// the end of each of the window's renders (before any read-back) and on
/// asking. One watch a window (WatchGLErrors()). With
/// VTKDEFERRED_GL_ERROR_BACKTRACE set, each error prints where it was made.
class GLErrorWatch
{
public:
  explicit GLErrorWatch(vtkRenderWindow* window)
    : Window(window)
  {
    vtkNew<vtkCallbackCommand> end;
    end->SetClientData(this);
    end->SetCallback([](vtkObject*, unsigned long, void* watch, void*)
      { static_cast<GLErrorWatch*>(watch)->Collect(); });
    this->EndObserver = window->AddObserver(vtkCommand::EndEvent, end);
    if (!window->GetNeverRendered())
    {
      this->Collect(); // what is pending from before is not this watch's
      this->Errors = 0;
    }
  }
  ~GLErrorWatch()
  {
    if (this->Window)
    {
      this->Window->RemoveObserver(this->EndObserver);
      if (this->DebugOutput)
      {
        this->Window->MakeCurrent();
        glDebugMessageCallback(nullptr, nullptr);
        glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDisable(GL_DEBUG_OUTPUT);
      }
    }
  }
  GLErrorWatch(const GLErrorWatch&) = delete;
  GLErrorWatch& operator=(const GLErrorWatch&) = delete;

  /// The errors made since the watch began or since the last Take(),
  /// pending ones included.
  int Take()
  {
    if (this->Window && !this->Window->GetNeverRendered())
    {
      this->Collect();
    }
    const int errors = this->Errors;
    this->Errors = 0;
    return errors;
  }
  /// Whether errors come from the debug callback (else from glGetError()).
  bool GetDebugOutput() const { return this->DebugOutput; }
  /// The last error's message (the debug callback's) or code.
  const std::string& GetLast() const { return this->Last; }

private:
  static void VTKDEFERRED_TEST_GL_CALLBACK OnMessage(GLenum, GLenum type, GLuint, GLenum,
    GLsizei, const GLchar* message, const void* watch)
  {
    if (type == GL_DEBUG_TYPE_ERROR)
    {
      auto* self = static_cast<GLErrorWatch*>(const_cast<void*>(watch));
      ++self->Errors;
      self->Last = message ? message : "";
      std::printf("GL ERROR: %s\n", self->Last.c_str());
#if defined(__GLIBC__)
      if (std::getenv("VTKDEFERRED_GL_ERROR_BACKTRACE"))
      {
        std::fflush(stdout);
        void* frames[32];
        backtrace_symbols_fd(frames, backtrace(frames, 32), 1); // where it was made
      }
#endif
    }
  }
  // In the window's context: debug output on once, then what glGetError()
  // holds (counted only without debug output, which saw each already).
  void Collect()
  {
    this->Window->MakeCurrent();
    if (!this->Installed)
    {
      this->Installed = true;
      if (glDebugMessageCallback)
      {
        while (glGetError() != GL_NO_ERROR)
        {
          ++this->Errors; // made before the callback was there
        }
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(&GLErrorWatch::OnMessage, this);
        this->DebugOutput = glIsEnabled(GL_DEBUG_OUTPUT) == GL_TRUE;
      }
    }
    for (int pending = 0; pending < 100; ++pending)
    {
      const GLenum code = glGetError();
      if (code == GL_NO_ERROR)
      {
        break;
      }
      if (!this->DebugOutput)
      {
        ++this->Errors;
        this->Last = "GL error " + std::to_string(code);
      }
    }
  }

  vtkWeakPointer<vtkRenderWindow> Window;
  unsigned long EndObserver = 0;
  bool Installed = false;
  bool DebugOutput = false;
  int Errors = 0;
  std::string Last;
};

/// The watches of the windows the tests make (WatchGLErrors()).
inline std::map<vtkRenderWindow*, std::unique_ptr<GLErrorWatch>>& Watches()
{
  static std::map<vtkRenderWindow*, std::unique_ptr<GLErrorWatch>> watches;
  return watches;
}

/// Watch `window`'s GL errors until it is deleted (vtkGBufferTest::MakeWindow()
/// does for every window it makes): GLErrors() then reads its watch.
inline void WatchGLErrors(vtkRenderWindow* window)
{
  if (Watches().count(window))
  {
    return;
  }
  Watches()[window].reset(new GLErrorWatch(window));
  vtkNew<vtkCallbackCommand> gone;
  gone->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { Watches().erase(static_cast<vtkRenderWindow*>(caller)); });
  window->AddObserver(vtkCommand::DeleteEvent, gone);
}

/// The GL errors of the window's context since the last call: its watch's
/// (every error, however VTK drained it since) where it has one, else those
/// pending now (cleared by asking; VTK 9.1's ReadPixels drains them first).
inline int GLErrors(vtkRenderWindow* window)
{
  auto watch = Watches().find(window);
  if (watch != Watches().end())
  {
    return watch->second->Take();
  }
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
