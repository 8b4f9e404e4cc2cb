// vtkdeferred-render's input: the formats it reads, each file read into
// data (a dataset or a molecule) or an importer's actors, with its time
// steps; and the one-line failures (exit 2) the command gives.
#ifndef vtkdeferred_render_input_h
#define vtkdeferred_render_input_h

#include "vtkActor.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace vtkdeferred_render
{
// Where the run's one line goes: stderr, or, in the child process that
// does the work, a file its parent reads (see Supervise()).
extern FILE* Messages;

// Bad input: one line, exit code 2.
[[noreturn]] void Fail(const std::string& message);

// What the run is doing (Doing), for the line its parent prints if it
// crashes.
extern std::string Doing;
void Progress(const std::string& what);

// A number as a user writes it (%g).
std::string Number(double value);

// ".vtp" of "a/b.VTP"; "" without one.
std::string Extension(const std::string& path);

// VTK's own errors and warnings, kept rather than printed, while one lives:
// a reader that complains has not read the whole file.
class MessageCatcher;
class Quiet
{
public:
  Quiet();
  ~Quiet();
  Quiet(const Quiet&) = delete;
  Quiet& operator=(const Quiet&) = delete;
  // The first complaint's message (its last line), "" when none.
  const std::string& GetFirstComplaint() const;

private:
  vtkSmartPointer<MessageCatcher> Catcher;
  vtkSmartPointer<vtkOutputWindow> Previous;
  int Verbosity;
};

// One input file, read.
struct Input
{
  std::string Path;
  std::string Format; // what it is, e.g. "Exodus II"
  // Its data at the first time step: a dataset (composite data comes as
  // its surfaces in one vtkPolyData) or a vtkMolecule; null for a scene.
  vtkSmartPointer<vtkDataObject> Data;
  // An importer's scene (3D Studio, glTF, Wavefront with materials): its
  // actors with their materials and textures.
  std::vector<vtkSmartPointer<vtkActor>> Actors;
  // Its time steps, ascending; empty when it has none.
  std::vector<double> Times;
  // Its data at time `time` (the last step at or before it), for a file
  // with time steps.
  std::function<vtkSmartPointer<vtkDataObject>(double time)> ReadAt;
};

// Reads `path` with the reader its extension (or its content) names; fails
// with one line naming the file, the damage, or the VTK module missing.
Input Open(const std::string& path);

// The formats, one line each: extensions, what they are, VTK's reader and
// module, and whether this build has it.
std::string FormatTable();

// The extensions this build reads, for the usage text.
std::string ReadableExtensions();
}

#endif
