// vtkdeferred-render: render real data through vtkDeferredPipeline to PNG.
//
//   vtkdeferred-render INPUT... -o OUT.png [--size WxH] [--color-by ARRAY]
//       [--contour VALUE] [--volume] [--ssao] [--motion-blur]
//       [--anti-aliasing] [--lights N] [--azimuth DEG] [--elevation DEG]
//       [--turntable N] [--report] [--help]
//
// Reads .vtp .vtu .vts .vti .vtk (legacy, any dataset type), .stl .ply .obj
// .pdb .slc .dem; several files go into one scene. Volumetric data (image
// data, grids) shows its surface, or the isosurface of its first point
// scalars at --contour VALUE, or a volume rendering with --volume (image
// data). --color-by colours by a named point or cell array through a lookup
// table, with a scalar bar (without it, named point scalars colour the
// data, as in VTK); molecules (.pdb) are drawn by vtkMoleculeMapper;
// an elevation model (.dem) is warped by its height. --turntable N writes N
// frames OUT_0000.png ... turning the camera 360 / N degrees a frame (motion
// blurred with --motion-blur). --report prints the pipeline's frame report.
//
// Bad input gets one line on stderr naming the problem and exit code 2.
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
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkMolecule.h"
#include "vtkMoleculeMapper.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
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
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWarpScalar.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLStructuredGridReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* const Usage =
  "usage: vtkdeferred-render INPUT... -o OUT.png [--size WxH] [--color-by ARRAY]\n"
  "    [--contour VALUE] [--volume] [--ssao] [--motion-blur] [--anti-aliasing]\n"
  "    [--lights N] [--azimuth DEG] [--elevation DEG] [--turntable N] [--report] [--help]\n"
  "Reads .vtp .vtu .vts .vti .vtk .stl .ply .obj .pdb .slc .dem.\n";

// Bad input: one line, exit code 2.
[[noreturn]] void Fail(const std::string& message)
{
  std::fprintf(stderr, "vtkdeferred-render: %s\n", message.c_str());
  std::exit(2);
}

struct Options
{
  std::vector<std::string> Inputs;
  std::string Output;
  int Width = 800;
  int Height = 600;
  std::string ColorBy;
  bool Contour = false;
  double ContourValue = 0.0;
  bool Volume = false;
  bool SSAO = false;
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

// Silences VTK's own error and warning output while a file is read or
// written: what went wrong is told in one line afterwards.
class Quiet
{
public:
  Quiet() { vtkObject::GlobalWarningDisplayOff(); }
  ~Quiet() { vtkObject::GlobalWarningDisplayOn(); }
};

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
  const bool molecule = extension == ".pdb";
  vtkSmartPointer<vtkDataObject> data;
  {
    Quiet quiet;
    reader->Update();
    // A molecule reader's port 1 is the molecule.
    data = reader->GetOutputDataObject(molecule ? 1 : 0);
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
  bool& haveBar)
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
  double range[2];
  array->GetRange(range, array->GetNumberOfComponents() > 1 ? -1 : 0);
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.667, 0.0);
  table->SetTableRange(range);
  table->Build();
  mapper->SetLookupTable(table);
  mapper->SetScalarModeToUsePointFieldData();
  if (!points)
  {
    mapper->SetScalarModeToUseCellFieldData();
  }
  mapper->SelectColorArray(name.c_str());
  if (array->GetNumberOfComponents() > 1)
  {
    table->SetVectorModeToMagnitude();
  }
  mapper->SetScalarRange(range);
  mapper->ScalarVisibilityOn();
  if (!haveBar)
  {
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(table);
    bar->SetTitle(name.c_str());
    bar->SetNumberOfLabels(5);
    bar->SetPosition(0.88, 0.1);
    bar->SetPosition2(0.1, 0.8);
    renderer->AddViewProp(bar);
    haveBar = true;
  }
  return true;
}

// Add one file's props to the renderer.
void AddData(const std::string& path, vtkDataObject* data, const Options& options,
  vtkRenderer* renderer, bool& haveBar)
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
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(shown);
  mapper->ScalarVisibilityOff();
  if (!options.ColorBy.empty() && !ColorBy(mapper, shown, options.ColorBy, renderer, haveBar))
  {
    Fail(
      "no array '" + options.ColorBy + "' in " + path + " (its arrays: " + ArrayNames(shown) + ")");
  }
  // Without --color-by, data with named point scalars (an elevation, a
  // volume's values on its surface) is coloured by them, as VTK does.
  vtkDataArray* scalars = shown->GetPointData()->GetScalars();
  if (options.ColorBy.empty() && scalars && scalars->GetName() &&
    scalars->GetNumberOfComponents() == 1 && !options.Contour)
  {
    ColorBy(mapper, shown, scalars->GetName(), renderer, haveBar);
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

int main(int argc, char* argv[])
{
  const Options options = ParseOptions(argc, argv);
  std::vector<vtkSmartPointer<vtkDataObject>> data;
  for (const std::string& path : options.Inputs)
  {
    data.push_back(Read(path));
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.12, 0.13, 0.16);
  renderer->SetBackground2(0.32, 0.34, 0.4);
  renderer->GradientBackgroundOn();
  bool haveBar = false;
  for (size_t k = 0; k < data.size(); ++k)
  {
    AddData(options.Inputs[k], data[k], options, renderer, haveBar);
  }
  if (options.Lights > 0)
  {
    AddLights(renderer, options.Lights);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(renderer);

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetSSAO(options.SSAO);
  pipeline->SetMotionBlur(options.MotionBlur);
  pipeline->SetAntiAliasing(options.AntiAliasing);
  renderer->SetPass(pipeline);
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Azimuth(options.Azimuth);
  camera->Elevation(options.Elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();

  // Anti-aliasing converges over still frames; a turntable's first frame
  // is drawn once still so that the blur has a previous frame.
  const int stillFrames = options.AntiAliasing ? 16 : 1;
  for (int frame = 0; frame < stillFrames; ++frame)
  {
    window->Render();
  }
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
