// vtkdeferred-render: render real data through vtkDeferredPipeline to PNG.
//
//   vtkdeferred-render INPUT... -o OUT.png [--size WxH] [--color-by ARRAY]
//       [--contour VALUE] [--volume] [--ssao] [--eye-dome-lighting] [--outlines]
//       [--motion-blur] [--anti-aliasing] [--lights N] [--azimuth DEG] [--elevation DEG]
//       [--turntable N] [--direct-colors] [--report] [--help]
//
// Reads .vtp .vtu .vts .vti .vtk (legacy, any dataset type), .stl .ply .obj
// .pdb .slc .dem; several files go into one scene. Volumetric data (image
// data, grids) shows its surface, or the isosurface of its first point
// scalars at --contour VALUE, or a volume rendering with --volume (image
// data). --color-by colours by a named point or cell array through a lookup
// table, with a scalar bar (without it, point scalars colour the data, as
// in VTK); single-component scalars of any type (unsigned char CT values
// too) go through the lookup table, and so do 3- and 4-component unsigned
// char ones unless --direct-colors shows them as colours; an MNI .obj is
// told from a Wavefront one by its first line; flat data is seen at three
// quarters of its largest face; molecules (.pdb) are drawn by vtkMoleculeMapper;
// an elevation model (.dem) is warped by its height. --turntable N writes N
// frames OUT_0000.png ... turning the camera 360 / N degrees a frame (motion
// blurred with --motion-blur). --report prints the pipeline's frame report.
//
// Bad input gets one line on stderr naming the problem and exit code 2:
// bad options, unreadable files, and damaged ones: a reader's error or
// warning, a size the file's header declares and the file lacks, a reader
// or filter that crashes or hangs (the work runs in a child process).
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourFilter.h"
#include "vtkDEMReader.h"
#include "vtkDataSetMapper.h"
#include "vtkDataSetReader.h"
#include "vtkDeferredPipeline.h"
#include "vtkImageData.h"
#include "vtkImageDataGeometryFilter.h"
#include "vtkLight.h"
#include "vtkLogger.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkMolecule.h"
#include "vtkMoleculeMapper.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#if VTKDEFERRED_RENDER_HAVE_MNI
#include "vtkMNIObjectReader.h"
#endif
#include "vtkOutputWindow.h"
#include "vtkPDBReader.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSLCReader.h"
#include "vtkSTLReader.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWarpScalar.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLStructuredGridReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const char* const Usage =
  "usage: vtkdeferred-render INPUT... -o OUT.png [--size WxH] [--color-by ARRAY]\n"
  "    [--contour VALUE] [--volume] [--ssao] [--eye-dome-lighting] [--outlines]\n"
  "    [--motion-blur] [--anti-aliasing] [--lights N] [--azimuth DEG] [--elevation DEG]\n"
  "    [--turntable N] [--direct-colors] [--report] [--help]\n"
  "Reads .vtp .vtu .vts .vti .vtk .stl .ply .obj .pdb .slc .dem.\n";

// Where the run's one line goes: stderr, or, in the child process that
// does the work (Supervise), a file its parent reads.
FILE* Messages = nullptr;

// Bad input: one line, exit code 2.
[[noreturn]] void Fail(const std::string& message)
{
  std::fprintf(Messages ? Messages : stderr, "vtkdeferred-render: %s\n", message.c_str());
  std::fflush(nullptr);
  std::_Exit(2);
}

// What the run is doing, for the line its parent prints if it crashes.
std::string Doing = "its work";
void Progress(const std::string& what)
{
  Doing = what;
  if (Messages)
  {
    std::fprintf(Messages, "doing: %s\n", what.c_str());
    std::fflush(Messages);
  }
}

struct Options
{
  std::vector<std::string> Inputs;
  std::string Output;
  int Width = 800;
  int Height = 600;
  std::string ColorBy;
  bool DirectColors = false;
  bool Contour = false;
  double ContourValue = 0.0;
  bool Volume = false;
  bool SSAO = false;
  bool EyeDomeLighting = false;
  bool Outlines = false;
  bool MotionBlur = false;
  bool AntiAliasing = false;
  int Lights = 0;
  double Azimuth = 0.0;
  double Elevation = 0.0;
  int Turntable = 0;
  bool Report = false;
};

// A number for `option`, the whole of `text`.
double ParseNumber(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || !end || *end != '\0' || !std::isfinite(value))
  {
    Fail(option + " needs a number, not '" + text + "'");
  }
  return value;
}

int ParseCount(const std::string& option, const std::string& text, int lowest, int highest)
{
  const double value = ParseNumber(option, text);
  if (value != std::floor(value) || value < lowest || value > highest)
  {
    Fail(option + " needs a whole number from " + std::to_string(lowest) + " to " +
      std::to_string(highest) + ", not '" + text + "'");
  }
  return static_cast<int>(value);
}

Options ParseOptions(int argc, char* argv[])
{
  Options options;
  auto value = [&](int& i, const std::string& option) -> std::string
  {
    if (i + 1 >= argc)
    {
      Fail(option + " needs a value");
    }
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      std::fputs(Usage, stdout);
      std::exit(0);
    }
    else if (arg == "-o" || arg == "--output")
    {
      options.Output = value(i, arg);
    }
    else if (arg == "--size")
    {
      const std::string size = value(i, arg);
      const size_t x = size.find('x');
      if (x == std::string::npos)
      {
        Fail("--size needs WxH (say 800x600), not '" + size + "'");
      }
      options.Width = ParseCount("--size", size.substr(0, x), 1, 16384);
      options.Height = ParseCount("--size", size.substr(x + 1), 1, 16384);
    }
    else if (arg == "--color-by")
    {
      options.ColorBy = value(i, arg);
    }
    else if (arg == "--contour")
    {
      options.Contour = true;
      options.ContourValue = ParseNumber(arg, value(i, arg));
    }
    else if (arg == "--volume")
    {
      options.Volume = true;
    }
    else if (arg == "--ssao")
    {
      options.SSAO = true;
    }
    else if (arg == "--eye-dome-lighting")
    {
      options.EyeDomeLighting = true;
    }
    else if (arg == "--outlines")
    {
      options.Outlines = true;
    }
    else if (arg == "--motion-blur")
    {
      options.MotionBlur = true;
    }
    else if (arg == "--anti-aliasing")
    {
      options.AntiAliasing = true;
    }
    else if (arg == "--lights")
    {
      options.Lights = ParseCount(arg, value(i, arg), 0, 4096);
    }
    else if (arg == "--azimuth")
    {
      options.Azimuth = ParseNumber(arg, value(i, arg));
    }
    else if (arg == "--elevation")
    {
      options.Elevation = ParseNumber(arg, value(i, arg));
    }
    else if (arg == "--turntable")
    {
      options.Turntable = ParseCount(arg, value(i, arg), 1, 100000);
    }
    else if (arg == "--report")
    {
      options.Report = true;
    }
    else if (arg == "--direct-colors")
    {
      options.DirectColors = true;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      Fail("unknown option " + arg + " (--help lists them)");
    }
    else
    {
      options.Inputs.push_back(arg);
    }
  }
  if (options.Inputs.empty())
  {
    Fail("no input file (--help for usage)");
  }
  if (options.Output.empty())
  {
    Fail("no output file: -o OUT.png");
  }
  if (options.Contour && options.Volume)
  {
    Fail("--contour and --volume exclude each other");
  }
  return options;
}

// A number as a user writes it (%g).
std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

std::string Extension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// VTK's own errors and warnings while a file is read or written: kept, not
// printed. A reader that complains has not read the whole file (a cut or
// damaged one), so its first complaint is told in one line and the file is
// refused (exit 2), rather than a partial picture drawn.
class MessageCatcher : public vtkOutputWindow
{
public:
  static MessageCatcher* New()
  {
    auto* catcher = new MessageCatcher;
    catcher->InitializeObjectBase();
    return catcher;
  }
  vtkTypeMacro(MessageCatcher, vtkOutputWindow);
  void DisplayErrorText(const char* text) override { this->Keep(text); }
  void DisplayWarningText(const char* text) override { this->Keep(text); }
  void DisplayGenericWarningText(const char* text) override { this->Keep(text); }
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  std::string First; // the first complaint's message (its last line)

private:
  void Keep(const char* text)
  {
    // An information key of a module this program does not link (an
    // Exodus key kept in a .vtu's field data): metadata, not damage.
    if (!this->First.empty() || !text || std::strstr(text, "Could not locate key"))
    {
      return;
    }
    // "ERROR: In file.cxx, line N\nvtkReader (0x...): message\n\n": the message.
    std::string message(text);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    {
      message.pop_back();
    }
    const size_t line = message.rfind('\n');
    message = line == std::string::npos ? message : message.substr(line + 1);
    const size_t colon = message.find("): ");
    this->First = colon == std::string::npos ? message : message.substr(colon + 3);
    // Readers quote the bytes they choked on: one printable line.
    for (char& c : this->First)
    {
      c = (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) ? '?' : c;
    }
    if (this->First.size() > 200)
    {
      this->First = this->First.substr(0, 200) + "...";
    }
    if (this->First.empty())
    {
      this->First = "(no message)";
    }
  }
};

// Makes a MessageCatcher VTK's output window for its lifetime.
class Quiet
{
public:
  Quiet()
    : Previous(vtkOutputWindow::GetInstance())
    , Verbosity(vtkLogger::GetCurrentVerbosityCutoff())
  {
    vtkOutputWindow::SetInstance(this->Catcher);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // VTK's logger prints them too
  }
  ~Quiet()
  {
    vtkLogger::SetStderrVerbosity(this->Verbosity);
    vtkOutputWindow::SetInstance(this->Previous);
  }
  const std::string& GetFirstComplaint() const { return this->Catcher->First; }

private:
  vtkNew<MessageCatcher> Catcher;
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkLogger::Verbosity Verbosity;
};

// Formats that declare their size in their header, cut short, are read
// by VTK without a complaint: what is missing is told here (exit 2).
// Binary STL: 84 bytes and 50 a triangle; PLY: the elements its header
// declares; DEM: whole records of 1024 bytes. Text formats that declare no
// size (OBJ, PDB, ASCII STL) can lose lines at their end without a trace.
void CheckDeclaredSize(
  const std::string& path, const std::string& extension, long long size, vtkDataSet* data)
{
  std::ifstream file(path, std::ios::binary);
  if (extension == ".stl" && !data)
  {
    char header[84] = {};
    file.read(header, sizeof(header));
    const bool text = std::string(header, header + 5) == "solid" &&
      std::all_of(
        header, header + 80, [](char c) { return c == 0 || std::isprint(c) || std::isspace(c); });
    if (!text && file.gcount() == 84)
    {
      unsigned char count[4];
      std::copy(header + 80, header + 84, count);
      const long long triangles =
        count[0] | (count[1] << 8) | (count[2] << 16) | (static_cast<long long>(count[3]) << 24);
      const long long expected = 84 + 50 * triangles;
      if (size < expected)
      {
        Fail(path + " is cut short: its header declares " + std::to_string(triangles) +
          " triangles (" + std::to_string(expected) + " bytes), the file has " +
          std::to_string(size) + " bytes");
      }
    }
  }
  else if (extension == ".ply" && data)
  {
    // The header: its format, and each element's count and record (fixed
    // properties in bytes; a list, such as a face's vertices, counts the
    // size of its count only: a lower bound).
    std::string line, format;
    std::vector<std::pair<std::string, long long>> elements;
    std::vector<long long> recordBytes;
    bool ended = false;
    const auto bytesOf = [](const std::string& type) -> long long
    {
      if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
      {
        return 1;
      }
      if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
      {
        return 2;
      }
      return type == "double" || type == "float64" ? 8 : 4;
    };
    while (!ended && std::getline(file, line))
    {
      ended = line.compare(0, 10, "end_header") == 0;
      std::istringstream words(line);
      std::string keyword, first, second;
      words >> keyword >> first >> second;
      if (keyword == "format")
      {
        format = first;
      }
      else if (keyword == "element")
      {
        elements.emplace_back(first, std::atoll(second.c_str()));
        recordBytes.push_back(0);
      }
      else if (keyword == "property" && !recordBytes.empty())
      {
        recordBytes.back() += bytesOf(first == "list" ? second : first);
      }
    }
    if (!ended)
    {
      Fail(path + " is cut short: its header has no end_header");
    }
    long long records = 0, leastBytes = 0;
    for (size_t e = 0; e < elements.size(); ++e)
    {
      records += elements[e].second;
      leastBytes += elements[e].second * recordBytes[e];
    }
    if (format == "ascii")
    {
      long long lines = 0;
      while (lines < records && std::getline(file, line))
      {
        lines += line.find_first_not_of(" \t\r") != std::string::npos ? 1 : 0;
      }
      if (lines < records)
      {
        Fail(path + " is cut short: its header declares " + std::to_string(records) +
          " records, the file has " + std::to_string(lines));
      }
    }
    else if (size - static_cast<long long>(file.tellg()) < leastBytes)
    {
      Fail(path + " is cut short: its header declares at least " + std::to_string(leastBytes) +
        " bytes of data, the file has " +
        std::to_string(size - static_cast<long long>(file.tellg())));
    }
  }
  else if (extension == ".stl" && data)
  {
    // An ASCII STL ends with its endsolid line.
    char start[5] = {};
    file.read(start, 5);
    if (std::string(start, start + 5) == "solid" && size > 5)
    {
      const long long tail = std::min<long long>(size, 256);
      std::string end(static_cast<size_t>(tail), ' ');
      file.clear();
      file.seekg(size - tail);
      file.read(&end[0], tail);
      const bool text = std::all_of(end.begin(), end.end(),
        [](char c) { return std::isprint(static_cast<unsigned char>(c)) || std::isspace(c); });
      if (text && end.find("endsolid") == std::string::npos)
      {
        Fail(path + " is cut short: an ASCII STL ends with endsolid, this one does not");
      }
    }
  }
  else if (extension == ".vtk" && data)
  {
    // An ASCII legacy file: the numbers its sections declare, at least
    // (points 3 a point, cells their size, cell types and attributes one or
    // more a tuple), against the numbers it holds.
    std::string line;
    for (int k = 0; k < 3 && std::getline(file, line); ++k)
    {
    }
    if (line.compare(0, 5, "ASCII") == 0)
    {
      long long declared = 0, numbers = 0, tuples = 0;
      std::string word;
      while (file >> word)
      {
        const char c = word[0];
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.')
        {
          ++numbers;
          continue;
        }
        long long a = 0, b = 0;
        if (word == "POINTS" && file >> a >> word)
        {
          declared += 3 * a;
        }
        else if ((word == "CELLS" || word == "POLYGONS" || word == "LINES" || word == "VERTICES" ||
                   word == "TRIANGLE_STRIPS") &&
          file >> a >> b)
        {
          declared += b;
        }
        else if (word == "CELL_TYPES" && file >> a)
        {
          declared += a;
        }
        else if ((word == "POINT_DATA" || word == "CELL_DATA") && file >> a)
        {
          tuples = a;
        }
        else if (word == "SCALARS" || word == "VECTORS" || word == "NORMALS")
        {
          std::string name, type, rest;
          file >> name >> type;
          std::getline(file, rest);
          const long long components =
            word == "SCALARS" ? std::max(1LL, std::atoll(rest.c_str())) : 3;
          declared += components * tuples;
        }
      }
      if (numbers < declared)
      {
        Fail(path + " is cut short: its sections declare at least " + std::to_string(declared) +
          " numbers, the file holds " + std::to_string(numbers));
      }
    }
  }
  else if (extension == ".dem" && (size < 1024 || size % 1024 != 0))
  {
    Fail(path +
      " is cut short: an elevation model is whole records of 1024 bytes, the file "
      "has " +
      std::to_string(size) + " bytes");
  }
}

// An MNI object file (BIC's surface format, also .obj) starts with its
// object class: an upper-case letter (P polygons, L lines...) and numbers
// when ASCII, a lower-case one and binary data when binary. Wavefront files
// start with lower-case keywords and text (v, vn, f, o, g, #, mtllib...).
bool IsMNIObject(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  char head[12] = {};
  file.read(head, sizeof(head));
  const std::streamsize n = file.gcount();
  if (n < 2)
  {
    return false;
  }
  if (std::strchr("PLMFXQTV", head[0]) && head[0] && (head[1] == ' ' || head[1] == '\t'))
  {
    return true;
  }
  if (!std::strchr("plmfxqtv", head[0]) || !head[0])
  {
    return false;
  }
  for (std::streamsize k = 1; k < n; ++k)
  {
    const unsigned char c = static_cast<unsigned char>(head[k]);
    if (!std::isprint(c) && !std::isspace(c))
    {
      return true; // binary data after the class letter
    }
  }
  return false;
}

// Read one file; fails with a line naming it.
vtkSmartPointer<vtkDataObject> Read(const std::string& path)
{
  struct stat status;
  if (stat(path.c_str(), &status) != 0)
  {
    Fail("cannot read " + path + " (no such file)");
  }
  if (S_ISDIR(status.st_mode))
  {
    Fail("cannot read " + path + ": it is a directory");
  }
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe)
    {
      Fail("cannot read " + path + " (not readable)");
    }
    if (probe.peek() == std::ifstream::traits_type::eof())
    {
      Fail(path + " is empty");
    }
  }
  const std::string extension = Extension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".vtu")
  {
    auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".vts")
  {
    auto r = vtkSmartPointer<vtkXMLStructuredGridReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".vti")
  {
    auto r = vtkSmartPointer<vtkXMLImageDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".vtk")
  {
    auto r = vtkSmartPointer<vtkDataSetReader>::New();
    r->SetFileName(path.c_str());
    r->ReadAllScalarsOn();
    r->ReadAllVectorsOn();
    r->ReadAllFieldsOn();
    reader = r;
  }
  else if (extension == ".stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".obj" && IsMNIObject(path))
  {
#if VTKDEFERRED_RENDER_HAVE_MNI
    auto r = vtkSmartPointer<vtkMNIObjectReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
#else
    Fail(path +
      " is an MNI object file (not Wavefront): this build reads none (its VTK lacks "
      "IOMINC)");
#endif
  }
  else if (extension == ".obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".pdb")
  {
    auto r = vtkSmartPointer<vtkPDBReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".slc")
  {
    auto r = vtkSmartPointer<vtkSLCReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".dem")
  {
    auto r = vtkSmartPointer<vtkDEMReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    Fail("unknown file type '" + (extension.empty() ? path : extension) + "' of " + path +
      " (reads .vtp .vtu .vts .vti .vtk .stl .ply .obj .pdb .slc .dem)");
  }
  // The sizes binary headers declare, checked before a reader meets them.
  CheckDeclaredSize(path, extension, static_cast<long long>(status.st_size), nullptr);
  const bool molecule = extension == ".pdb";
  vtkSmartPointer<vtkDataObject> data;
  {
    Quiet quiet;
    reader->Update();
    // A molecule reader's port 1 is the molecule.
    data = reader->GetOutputDataObject(molecule ? 1 : 0);
    if (!quiet.GetFirstComplaint().empty())
    {
      Fail(path + " is damaged or incomplete: VTK's reader says \"" + quiet.GetFirstComplaint() +
        "\"");
    }
  }
  vtkDataSet* dataset = vtkDataSet::SafeDownCast(data);
  vtkMolecule* atoms = vtkMolecule::SafeDownCast(data);
  bool sane = data &&
    (molecule ? atoms && atoms->GetNumberOfAtoms() > 0
              : dataset && dataset->GetNumberOfPoints() > 0);
  if (sane && dataset)
  {
    double bounds[6];
    dataset->GetBounds(bounds);
    for (double b : bounds)
    {
      sane = sane && std::isfinite(b);
    }
  }
  if (sane && extension == ".dem")
  {
    // An elevation model starts with a 1024-byte header (its A record) and
    // is a grid of heights.
    vtkImageData* heights = vtkImageData::SafeDownCast(data);
    int dimensions[3] = { 0, 0, 0 };
    if (heights)
    {
      heights->GetDimensions(dimensions);
    }
    sane = status.st_size >= 1024 && dimensions[0] > 1 && dimensions[1] > 1 &&
      heights->GetPointData()->GetScalars();
  }
  if (!sane)
  {
    Fail(path + " is corrupt or holds no data (nothing could be read)");
  }
  CheckDeclaredSize(path, extension, static_cast<long long>(status.st_size), dataset);
  auto copy = vtkSmartPointer<vtkDataObject>::Take(data->NewInstance());
  copy->ShallowCopy(data);
  return copy;
}

// The names of a dataset's point and cell arrays, for an error message.
std::string ArrayNames(vtkDataSet* data)
{
  std::string names;
  for (vtkFieldData* field : { static_cast<vtkFieldData*>(data->GetPointData()),
         static_cast<vtkFieldData*>(data->GetCellData()) })
  {
    for (int i = 0; i < field->GetNumberOfArrays(); ++i)
    {
      if (field->GetArrayName(i))
      {
        names += std::string(names.empty() ? "" : ", ") + field->GetArrayName(i);
      }
    }
  }
  return names.empty() ? "none" : names;
}

// Colour `mapper` by `name` (point arrays first, then cell arrays) through
// a lookup table over its range; adds a scalar bar once.
bool ColorBy(vtkMapper* mapper, vtkDataSet* data, const std::string& name, vtkRenderer* renderer,
  bool& haveBar, bool directColors)
{
  vtkDataArray* array = data->GetPointData()->GetArray(name.c_str());
  const bool points = array != nullptr;
  if (!array)
  {
    array = data->GetCellData()->GetArray(name.c_str());
  }
  if (!array)
  {
    return false;
  }
  mapper->SetScalarModeToUsePointFieldData();
  if (!points)
  {
    mapper->SetScalarModeToUseCellFieldData();
  }
  mapper->SelectColorArray(name.c_str());
  mapper->ScalarVisibilityOn();
  // Colours as they are: 3 or 4 unsigned char components, when asked.
  const int components = array->GetNumberOfComponents();
  if (directColors && array->GetDataType() == VTK_UNSIGNED_CHAR &&
    (components == 3 || components == 4))
  {
    mapper->SetColorModeToDirectScalars();
    return true;
  }
  // Everything else through the lookup table: VTK's default would show
  // unsigned char values (a CT or MR volume's) as grey levels themselves.
  mapper->SetColorModeToMapScalars();
  double range[2];
  array->GetRange(range, array->GetNumberOfComponents() > 1 ? -1 : 0);
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.667, 0.0);
  table->SetTableRange(range);
  table->Build();
  mapper->SetLookupTable(table);
  if (array->GetNumberOfComponents() > 1)
  {
    table->SetVectorModeToMagnitude();
  }
  mapper->SetScalarRange(range);
  if (!haveBar)
  {
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(table);
    bar->SetTitle(name.c_str());
    bar->SetNumberOfLabels(5);
    // One size for every title and label, whatever the length of the name
    // (VTK otherwise fits the title into the bar's width).
    bar->UnconstrainedFontSizeOn();
    bar->GetTitleTextProperty()->SetFontSize(16);
    bar->GetLabelTextProperty()->SetFontSize(12);
    bar->SetPosition(0.88, 0.1);
    bar->SetPosition2(0.1, 0.8);
    renderer->AddViewProp(bar);
    haveBar = true;
  }
  return true;
}

// Whether `data` has cells of two or three dimensions (surfaces, or
// volumes' faces): what SSAO darkens. Points and lines have none.
bool HasSurfaces(vtkDataSet* data)
{
  if (vtkPolyData* poly = vtkPolyData::SafeDownCast(data))
  {
    return poly->GetNumberOfPolys() + poly->GetNumberOfStrips() > 0;
  }
  if (vtkImageData::SafeDownCast(data))
  {
    int dimensions[3];
    vtkImageData::SafeDownCast(data)->GetDimensions(dimensions);
    return (dimensions[0] > 1) + (dimensions[1] > 1) + (dimensions[2] > 1) >= 2;
  }
  for (vtkIdType i = 0; i < data->GetNumberOfCells(); ++i)
  {
    switch (data->GetCellType(i))
    {
      case VTK_EMPTY_CELL:
      case VTK_VERTEX:
      case VTK_POLY_VERTEX:
      case VTK_LINE:
      case VTK_POLY_LINE:
      case VTK_QUADRATIC_EDGE:
      case VTK_CUBIC_LINE:
        break;
      default:
        return true;
    }
  }
  return false;
}

// Add one file's props to the renderer.
void AddData(const std::string& path, vtkDataObject* data, const Options& options,
  vtkRenderer* renderer, bool& haveBar, bool& surfaces)
{
  const std::string extension = Extension(path);
  if (extension == ".pdb")
  {
    vtkNew<vtkMoleculeMapper> mapper;
    mapper->SetInputData(vtkMolecule::SafeDownCast(data));
    mapper->UseBallAndStickSettings();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    surfaces = true; // spheres and sticks
    return;
  }
  vtkDataSet* dataset = vtkDataSet::SafeDownCast(data);
  vtkImageData* image = vtkImageData::SafeDownCast(data);
  if (options.Volume)
  {
    if (!image || !image->GetPointData()->GetScalars())
    {
      Fail("--volume needs image data with point scalars (.vti, .slc, structured points .vtk); " +
        path + " has none");
    }
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    vtkNew<vtkSmartVolumeMapper> mapper;
    mapper->SetInputData(image);
    vtkNew<vtkColorTransferFunction> colors;
    colors->AddRGBPoint(range[0], 0.1, 0.1, 0.3);
    colors->AddRGBPoint(0.5 * (range[0] + range[1]), 0.9, 0.5, 0.2);
    colors->AddRGBPoint(range[1], 1.0, 1.0, 0.9);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(range[0], 0.0);
    opacity->AddPoint(range[0] + 0.25 * (range[1] - range[0]), 0.0);
    opacity->AddPoint(range[1], 0.6);
    vtkNew<vtkVolumeProperty> property;
    property->SetColor(colors);
    property->SetScalarOpacity(opacity);
    property->SetInterpolationTypeToLinear();
    property->ShadeOn();
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(property);
    renderer->AddVolume(volume);
    surfaces = true; // its front
    return;
  }
  vtkSmartPointer<vtkDataSet> shown = dataset;
  if (options.Contour)
  {
    vtkDataArray* scalars = dataset->GetPointData()->GetScalars();
    for (int i = 0; !scalars && i < dataset->GetPointData()->GetNumberOfArrays(); ++i)
    {
      scalars = dataset->GetPointData()->GetArray(i);
    }
    if (!scalars || scalars->GetNumberOfComponents() != 1)
    {
      Fail("--contour needs point scalars; " + path + " has " + ArrayNames(dataset));
    }
    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(dataset);
    contour->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, scalars->GetName());
    contour->SetValue(0, options.ContourValue);
    contour->Update();
    shown = contour->GetOutput();
    if (shown->GetNumberOfCells() == 0)
    {
      double range[2];
      scalars->GetRange(range);
      Fail("--contour " + Number(options.ContourValue) + " gives no surface in " + path +
        " (its scalars range from " + Number(range[0]) + " to " + Number(range[1]) + ")");
    }
  }
  else if (extension == ".dem" && image)
  {
    // An elevation model: its surface warped by its height.
    vtkNew<vtkImageDataGeometryFilter> surface;
    surface->SetInputData(image);
    vtkNew<vtkWarpScalar> warp;
    warp->SetInputConnection(surface->GetOutputPort());
    warp->SetScaleFactor(2.0);
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputConnection(warp->GetOutputPort());
    normals->Update();
    shown = normals->GetOutput();
  }
  else if (vtkPolyData* poly = vtkPolyData::SafeDownCast(dataset))
  {
    if (!poly->GetPointData()->GetNormals() && poly->GetNumberOfPolys() > 0)
    {
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(poly);
      normals->SetFeatureAngle(50);
      normals->Update();
      shown = normals->GetOutput();
    }
  }
  surfaces = surfaces || HasSurfaces(shown);
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(shown);
  mapper->ScalarVisibilityOff();
  if (!options.ColorBy.empty() &&
    !ColorBy(mapper, shown, options.ColorBy, renderer, haveBar, options.DirectColors))
  {
    Fail(
      "no array '" + options.ColorBy + "' in " + path + " (its arrays: " + ArrayNames(shown) + ")");
  }
  // Without --color-by, data with point scalars (an elevation, a volume's
  // values on its surface, colours) is coloured by them, as VTK does.
  vtkDataArray* scalars = shown->GetPointData()->GetScalars();
  if (options.ColorBy.empty() && scalars && !options.Contour)
  {
    if (!scalars->GetName() || !*scalars->GetName())
    {
      scalars->SetName("scalars"); // (selected by name)
    }
    ColorBy(mapper, shown, scalars->GetName(), renderer, haveBar, options.DirectColors);
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.82, 0.75);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetSpecularPower(20);
  renderer->AddActor(actor);
}

// A dim headlight and `count` coloured point lights at random places in the
// data's bounds (grown by a tenth), each at full strength a quarter of
// their diagonal away (quadratic attenuation), together about three lights.
void AddLights(vtkRenderer* renderer, int count)
{
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return;
  }
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  renderer->RemoveAllLights();
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.3);
  renderer->AddLight(head);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(3);
  const double reach = 0.25 * std::max(diagonal, 1e-30);
  for (int i = 0; i < count; ++i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180);
    double rgb[3];
    vtkMath::HSVToRGB(random->GetNextRangeValue(0, 1), 0.8, 1.0, rgb, rgb + 1, rgb + 2);
    light->SetColor(rgb);
    double position[3];
    for (int k = 0; k < 3; ++k)
    {
      const double grow = 0.1 * (bounds[2 * k + 1] - bounds[2 * k]);
      position[k] = random->GetNextRangeValue(bounds[2 * k] - grow, bounds[2 * k + 1] + grow);
    }
    light->SetPosition(position);
    light->SetAttenuationValues(0.0, 0.0, 1.0 / (reach * reach));
    light->SetIntensity(std::min(1.0, 3.0 / count)); // together about three full lights
    renderer->AddLight(light);
  }
}

void WritePNG(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ShouldRerenderOff(); // this frame, as drawn (a blurred one stays blurred)
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(capture->GetOutputPort());
  writer->SetFileName(path.c_str());
  {
    Quiet quiet;
    writer->Write();
  }
  if (writer->GetErrorCode() != 0)
  {
    Fail("cannot write " + path);
  }
}

// Flat data (its thinnest extent under a thousandth of its largest),
// which VTK's default view may see edge on: a three-quarter view of its
// largest face (30 degrees up and round from the face's normal).
void ViewFlatData(vtkRenderer* renderer)
{
  double b[6];
  renderer->ComputeVisiblePropBounds(b);
  if (!vtkMath::AreBoundsInitialized(b))
  {
    return;
  }
  const double extent[3] = { b[1] - b[0], b[3] - b[2], b[5] - b[4] };
  const int thin = static_cast<int>(std::min_element(extent, extent + 3) - extent);
  const double largest = *std::max_element(extent, extent + 3);
  if (!(largest > 0.0) || extent[thin] > 1e-3 * largest)
  {
    return;
  }
  double normal[3] = { 0, 0, 0 };
  double up[3] = { 0, 0, 0 };
  normal[thin] = 1.0;
  up[(thin + 2) % 3] = 1.0; // an axis of the face
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* focal = camera->GetFocalPoint();
  const double distance = camera->GetDistance();
  camera->SetPosition(focal[0] + distance * normal[0], focal[1] + distance * normal[1],
    focal[2] + distance * normal[2]);
  camera->SetViewUp(up);
  camera->Azimuth(30);
  camera->Elevation(30);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
}

// OUT.png -> OUT_0007.png
std::string FrameName(const std::string& output, int frame)
{
  char number[16];
  std::snprintf(number, sizeof(number), "_%04d", frame);
  const std::string extension = Extension(output);
  const std::string stem =
    extension.empty() ? output : output.substr(0, output.size() - extension.size());
  return stem + number + (extension.empty() ? ".png" : extension);
}
}

// Some of VTK's readers and filters crash on damaged files (an uncaught
// exception, a bad read: a signal), and some of them print to stderr
// themselves. So the work runs in a child process (before any has been
// done here, so that no thread pool or GL context is copied into it), its
// stderr and its one line in files: a child that ends well has its stderr
// shown; one that fails has its line shown alone; one that dies by a
// signal, or runs for longer than RunSeconds, makes one line naming what it
// was doing, and exit 2.
const unsigned int RunSeconds = 300;

int Supervise(const std::function<int()>& run)
{
  FILE* messages = std::tmpfile();
  FILE* errors = std::tmpfile();
  std::fflush(nullptr);
  const pid_t child = messages && errors ? fork() : -1;
  if (child < 0)
  {
    return run(); // no child to spare: run here
  }
  if (child == 0)
  {
    Messages = messages;
    dup2(fileno(errors), STDERR_FILENO);
    alarm(RunSeconds);
    int status = 2;
    try
    {
      status = run();
    }
    catch (const std::exception& e)
    {
      Fail("VTK failed " + Doing + ": " + e.what());
    }
    catch (...)
    {
      Fail("VTK failed " + Doing);
    }
    std::fflush(nullptr);
    std::_Exit(status);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  auto lines = [](FILE* f)
  {
    std::vector<std::string> all;
    std::rewind(f);
    char buffer[4096];
    while (std::fgets(buffer, sizeof(buffer), f))
    {
      std::string line(buffer);
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r'))
      {
        line.pop_back();
      }
      all.push_back(line);
    }
    return all;
  };
  std::string doing = "its work", failure;
  for (const std::string& line : lines(messages))
  {
    if (line.compare(0, 7, "doing: ") == 0)
    {
      doing = line.substr(7);
    }
    else if (!line.empty())
    {
      failure = line;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
  {
    for (const std::string& line : lines(errors))
    {
      std::fprintf(stderr, "%s\n", line.c_str()); // VTK's warnings of a good run
    }
    return 0;
  }
  if (WIFEXITED(status) && !failure.empty())
  {
    std::fprintf(stderr, "%s\n", failure.c_str());
    return WEXITSTATUS(status);
  }
  const int signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (signal == SIGALRM)
  {
    std::fprintf(stderr, "vtkdeferred-render: %s took longer than %u s (a damaged file?)\n",
      doing.c_str(), RunSeconds);
  }
  else
  {
    std::fprintf(stderr, "vtkdeferred-render: VTK crashed (%s) %s: a damaged file?\n",
      signal ? strsignal(signal) : ("exit " + std::to_string(WEXITSTATUS(status))).c_str(),
      doing.c_str());
  }
  return 2;
}

int Run(const Options& options)
{
  std::vector<vtkSmartPointer<vtkDataObject>> data;
  for (const std::string& path : options.Inputs)
  {
    Progress("while reading " + path);
    data.push_back(Read(path));
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.12, 0.13, 0.16);
  renderer->SetBackground2(0.32, 0.34, 0.4);
  renderer->GradientBackgroundOn();
  bool haveBar = false;
  bool surfaces = false;
  for (size_t k = 0; k < data.size(); ++k)
  {
    Progress("while preparing " + options.Inputs[k]);
    AddData(options.Inputs[k], data[k], options, renderer, haveBar, surfaces);
  }
  // SSAO darkens surfaces: with points and lines only it has nothing to do.
  const bool ssao = options.SSAO && surfaces;
  if (options.SSAO && !surfaces)
  {
    std::fprintf(stderr,
      "vtkdeferred-render: --ssao: nothing here has surfaces for it to darken (points and "
      "lines only); drawn without it\n");
  }
  if (options.Lights > 0)
  {
    AddLights(renderer, options.Lights);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1); // VTK's default window: multisampled
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(renderer);

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetSSAO(ssao);
  pipeline->SetEyeDomeLighting(options.EyeDomeLighting);
  pipeline->SetOutlines(options.Outlines);
  pipeline->SetMotionBlur(options.MotionBlur);
  pipeline->SetAntiAliasing(options.AntiAliasing);
  renderer->SetPass(pipeline);
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  ViewFlatData(renderer);
  camera->Azimuth(options.Azimuth);
  camera->Elevation(options.Elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();

  std::string all;
  for (const std::string& path : options.Inputs)
  {
    all += (all.empty() ? "" : ", ") + path;
  }
  Progress("while drawing " + all);
  // Anti-aliasing (asked for, or the pipeline's own in a multisampled window
  // for a frame lit deferred) finishes its first frame in this one Render()
  // (jittered subframes, in any window); a turntable's first frame is drawn
  // once still so that the blur has a previous frame.
  pipeline->FinishFirstFrameOn();
  window->Render();
  if (options.Turntable == 0)
  {
    WritePNG(window, options.Output);
  }
  for (int frame = 0; frame < options.Turntable; ++frame)
  {
    camera->Azimuth(360.0 / options.Turntable);
    renderer->ResetCameraClippingRange();
    window->Render();
    WritePNG(window, FrameName(options.Output, frame));
  }
  if (options.Report)
  {
    pipeline->GetFrameReport()->Print(std::cout);
  }
  pipeline->ReleaseGraphicsResources(window);
  return EXIT_SUCCESS;
}

int main(int argc, char* argv[])
{
  const Options options = ParseOptions(argc, argv);
  return Supervise([&options] { return Run(options); });
}
