// vtkdeferred-render: render real data through vtkDeferredPipeline to PNG.
//
//   vtkdeferred-render INPUT... -o OUT.png [--size WxH] [--color-by ARRAY [--component C]]
//       [--contour VALUE] [--volume] [--ssao] [--eye-dome-lighting] [--outlines]
//       [--motion-blur] [--anti-aliasing] [--lights N] [--azimuth DEG] [--elevation DEG]
//       [--turntable N | --time T | --animate [--frames N]] [--direct-colors]
//       [--no-pipeline] [--report] [--time-limit S] [--formats] [--help]
//
// Reads what VTK reads (vtkdeferred-render-input.cxx, --formats): VTK's XML
// and legacy files and collections (.pvd), Exodus, EnSight, VTK HDF,
// MetaImage, NRRD, STL, PLY, OBJ (with its materials through VTK's
// importer), BYU, 3D Studio and glTF scenes, molecules, point clouds;
// several files go into one scene. Volumetric data (image data, grids)
// shows its surface, or the isosurface of its first point scalars at
// --contour VALUE, or a volume rendering with --volume (image data; four
// unsigned char components as RGBA). --color-by colours by a named point
// or cell array through a lookup table, with a scalar bar over the data's
// range (a vector by its magnitude, or by --component X|Y|Z|N); without it,
// point scalars colour the data, as in VTK; 3- and 4-component unsigned
// char ones show as colours with --direct-colors; flat data is seen at
// three quarters of its largest face; molecules are drawn by
// vtkMoleculeMapper; an elevation model (.dem) is warped by its height.
// --turntable N writes N frames OUT_0000.png ... turning the camera 360 / N
// degrees a frame; --time T draws the time step at T; --animate writes a
// frame a time step (or N frames over the time range with --frames N);
// --motion-blur blurs what moves between the frames of both, deforming
// data too. --no-pipeline draws VTK's own frame of the same scene.
// --report prints the pipeline's frame report. --time-limit S gives up
// after S seconds (300 by default), exit 2.
//
// Bad input gets one line on stderr naming the problem and exit code 2:
// bad options or options that do not apply, unreadable files, a format
// whose VTK module this build lacks, and damaged files: a reader's error or
// warning, a size the file's header declares and the file lacks, a reader
// or filter that crashes or hangs (the work runs in a child process).
#include "vtkdeferred-render-input.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourFilter.h"
#include "vtkDataSetMapper.h"
#include "vtkDeferredFrameReport.h"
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
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWarpScalar.h"
#include "vtkWindowToImageFilter.h"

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
#include <functional>
#include <iostream>
#include <string>
#include <vector>

using namespace vtkdeferred_render;

namespace
{
const char* const Usage =
  "usage: vtkdeferred-render INPUT... -o OUT.png [--size WxH] [--color-by ARRAY\n"
  "    [--component C]] [--contour VALUE] [--volume] [--ssao] [--eye-dome-lighting]\n"
  "    [--outlines] [--motion-blur] [--anti-aliasing] [--lights N] [--azimuth DEG]\n"
  "    [--elevation DEG] [--turntable N | --time T | --animate [--frames N]]\n"
  "    [--direct-colors] [--no-pipeline] [--report] [--time-limit S] [--formats] [--help]\n";

struct Options
{
  std::vector<std::string> Inputs;
  std::string Output;
  int Width = 800;
  int Height = 600;
  std::string ColorBy;
  std::string Component; // of a vector --color-by: "" for its magnitude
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
  bool HasTime = false;
  double Time = 0.0;
  bool Animate = false;
  int Frames = 0; // of --animate: 0 for one a time step
  bool NoPipeline = false;
  bool Report = false;
  int TimeLimit = 300; // seconds before the run is given up (a reader that hangs)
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
      std::printf("Reads %s (--formats: the readers).\n", ReadableExtensions().c_str());
      std::exit(0);
    }
    else if (arg == "--formats")
    {
      std::fputs(FormatTable().c_str(), stdout);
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
    else if (arg == "--component")
    {
      options.Component = value(i, arg);
    }
    else if (arg == "--time")
    {
      options.HasTime = true;
      options.Time = ParseNumber(arg, value(i, arg));
    }
    else if (arg == "--animate")
    {
      options.Animate = true;
    }
    else if (arg == "--frames")
    {
      options.Frames = ParseCount(arg, value(i, arg), 1, 100000);
    }
    else if (arg == "--time-limit")
    {
      options.TimeLimit = ParseCount(arg, value(i, arg), 1, 86400);
    }
    else if (arg == "--no-pipeline")
    {
      options.NoPipeline = true;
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
  // Options that do not apply: said, exit 2.
  if ((options.Turntable > 0) + options.HasTime + options.Animate > 1)
  {
    Fail("--turntable, --time and --animate exclude each other");
  }
  if (options.Frames > 0 && !options.Animate)
  {
    Fail("--frames applies to --animate only");
  }
  if (!options.Component.empty() && options.ColorBy.empty())
  {
    Fail("--component applies to --color-by only");
  }
  if (options.NoPipeline &&
    (options.SSAO || options.EyeDomeLighting || options.Outlines || options.MotionBlur ||
      options.AntiAliasing || options.Report))
  {
    Fail("--no-pipeline draws VTK's own frame: it has no --ssao, --eye-dome-lighting, "
         "--outlines, --motion-blur, --anti-aliasing or --report");
  }
  return options;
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

// What --report adds before the frame report (the colouring and its range).
std::vector<std::string> Notes;

// The component --component names of an array of `components`: X, Y, Z or
// a number; fails saying what it takes.
int ComponentIndex(const std::string& component, const std::string& name, int components)
{
  if (components == 1)
  {
    Fail("--component " + component + " does not apply: " + name + " has one component");
  }
  std::string upper = component;
  std::transform(upper.begin(), upper.end(), upper.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  int k = upper == "X" ? 0 : upper == "Y" ? 1 : upper == "Z" ? 2 : -1;
  if (k < 0 && !component.empty() &&
    std::all_of(component.begin(), component.end(), [](char c) { return std::isdigit(c); }))
  {
    k = std::atoi(component.c_str());
  }
  if (k < 0 || k >= components)
  {
    Fail(std::string("--component needs ") + (components == 2 ? "X, Y" : "X, Y, Z") +
      " or a number from 0 to " + std::to_string(components - 1) +
      " for " + name + " (" + std::to_string(components) + " components), not '" + component +
      "'");
  }
  return k;
}

// Colour `mapper` by `name` (point arrays first, then cell arrays) through
// a lookup table over its range (a vector's magnitude, or `component`);
// adds a scalar bar once, its labels the range with the digits it needs.
bool ColorBy(vtkMapper* mapper, vtkDataSet* data, const std::string& name,
  const std::string& component, vtkRenderer* renderer, bool& haveBar, bool directColors)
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
  if (directColors && component.empty() && array->GetDataType() == VTK_UNSIGNED_CHAR &&
    (components == 3 || components == 4))
  {
    mapper->SetColorModeToDirectScalars();
    Notes.push_back("Colour: " + name + " (its values as colours)");
    return true;
  }
  // Everything else through the lookup table: VTK's default would show
  // unsigned char values (a CT or MR volume's) as grey levels themselves.
  mapper->SetColorModeToMapScalars();
  const int k = component.empty() ? (components == 1 ? 0 : -1)
                                  : ComponentIndex(component, name, components);
  double range[2];
  array->GetRange(range, k); // (-1: the magnitude)
  const std::string what = components == 1 ? "" : k < 0 ? " (magnitude)"
                                                       : " (component " + std::to_string(k) + ")";
  Notes.push_back(
    "Colour: " + name + what + " over [" + Number(range[0]) + ", " + Number(range[1]) + "]");
  // A range too narrow for float (a unit normal's magnitude): one colour,
  // not its rounding noise stretched over the table.
  double shown[2] = { range[0], range[1] };
  const double scale = std::max(std::fabs(range[0]), std::fabs(range[1]));
  const bool constant = !(range[1] - range[0] > 1e-6 * scale);
  if (constant)
  {
    const double pad = std::max(1e-6 * scale, 1e-30);
    shown[0] -= pad;
    shown[1] += pad;
    std::fprintf(stderr,
      "vtkdeferred-render: --color-by %s: its %s is %s everywhere: one colour%s\n", name.c_str(),
      k < 0 ? "magnitude" : "value", Number(range[0]).c_str(),
      components > 1 && k < 0 ? " (--component picks one of its components)" : "");
  }
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.667, 0.0);
  table->SetTableRange(shown);
  if (components > 1)
  {
    if (k < 0)
    {
      table->SetVectorModeToMagnitude();
    }
    else
    {
      table->SetVectorModeToComponent();
      table->SetVectorComponent(k);
    }
  }
  table->Build();
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(shown);
  if (!haveBar)
  {
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(table);
    bar->SetTitle((name + what).c_str());
    bar->SetNumberOfLabels(constant ? 2 : 5);
    // The labels tell the range apart: as many digits as its width needs.
    const double width = range[1] - range[0];
    const int digits = constant || !(scale > 0)
      ? 3
      : std::min(12, std::max(3, 3 + static_cast<int>(std::ceil(std::log10(scale / width)))));
    bar->SetLabelFormat(("%-#." + std::to_string(digits) + "g").c_str());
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

// What an option that applies to data only says of a scene or a molecule.
void DataOnly(const Options& options, const Input& input, const std::string& what)
{
  for (const auto& option : { std::make_pair(options.Volume, "--volume"),
         std::make_pair(options.Contour, "--contour"),
         std::make_pair(!options.ColorBy.empty(), "--color-by") })
  {
    if (option.first)
    {
      Fail(std::string(option.second) + " does not apply to " + input.Path + ": it is " + what +
        " (" + input.Format + ")");
    }
  }
}

// A volume rendering of `image`'s point scalars: one component through a
// transfer function over its range, or four unsigned char ones as RGBA
// (VTK's dependent components: colour as it is, opacity from the fourth).
void AddVolume(const Input& input, vtkImageData* image, vtkRenderer* renderer,
  std::function<void(vtkDataObject*)>& show)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    Fail("--volume needs image data with point scalars (.vti, .slc, .mha, .nrrd, structured "
         "points .vtk); " +
      input.Path + " has none");
  }
  const int components = scalars->GetNumberOfComponents();
  const bool rgba = components == 4 && scalars->GetDataType() == VTK_UNSIGNED_CHAR;
  if (components != 1 && !rgba)
  {
    Fail("--volume draws one component through a transfer function, or 4 unsigned char ones as "
         "RGBA (as VTK does); " +
      input.Path + "'s scalars have " + std::to_string(components) + " components of type " +
      scalars->GetDataTypeAsString());
  }
  vtkNew<vtkSmartVolumeMapper> mapper;
  mapper->SetInputData(image);
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseFunction> opacity;
  if (rgba)
  {
    property->IndependentComponentsOff();
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(255.0, 1.0);
    Notes.push_back("Volume: " + input.Path + " as RGBA (its 4 unsigned char components)");
  }
  else
  {
    double range[2];
    scalars->GetRange(range);
    vtkNew<vtkColorTransferFunction> colors;
    colors->AddRGBPoint(range[0], 0.1, 0.1, 0.3);
    colors->AddRGBPoint(0.5 * (range[0] + range[1]), 0.9, 0.5, 0.2);
    colors->AddRGBPoint(range[1], 1.0, 1.0, 0.9);
    property->SetColor(colors);
    opacity->AddPoint(range[0], 0.0);
    opacity->AddPoint(range[0] + 0.25 * (range[1] - range[0]), 0.0);
    opacity->AddPoint(range[1], 0.6);
  }
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetShade(!rgba); // (shaded, VTK's RGBA volumes come out black here)
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkSmartVolumeMapper> kept = mapper.Get();
  const std::string path = input.Path;
  show = [kept, path](vtkDataObject* data)
  {
    vtkImageData* step = vtkImageData::SafeDownCast(data);
    if (!step)
    {
      Fail(path + ": a time step is not image data");
    }
    kept->SetInputData(step);
  };
}

// What a dataset shows: the isosurface at --contour, an elevation model
// warped by its height, poly data with normals; the dataset otherwise.
vtkSmartPointer<vtkDataSet> Shape(const Input& input, vtkDataSet* dataset, const Options& options)
{
  const std::string& path = input.Path;
  vtkSmartPointer<vtkDataSet> shown = dataset;
  vtkImageData* image = vtkImageData::SafeDownCast(dataset);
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
  else if (Extension(path) == ".dem" && image)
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
  return shown;
}

// Add one input's props to the renderer; `show` then puts another time
// step's data into them.
void AddData(const Input& input, const Options& options, vtkRenderer* renderer, bool& haveBar,
  bool& surfaces, std::function<void(vtkDataObject*)>& show)
{
  const std::string& path = input.Path;
  if (!input.Actors.empty())
  {
    // An importer's scene: its actors and their materials, as they are.
    DataOnly(options, input, "a scene of " + std::to_string(input.Actors.size()) + " actors");
    for (vtkActor* actor : input.Actors)
    {
      renderer->AddActor(actor);
    }
    surfaces = true;
    return;
  }
  if (vtkMolecule* molecule = vtkMolecule::SafeDownCast(input.Data))
  {
    DataOnly(options, input, "a molecule");
    vtkNew<vtkMoleculeMapper> mapper;
    mapper->SetInputData(molecule);
    mapper->UseBallAndStickSettings();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    surfaces = true; // spheres and sticks
    vtkSmartPointer<vtkMoleculeMapper> kept = mapper.Get();
    show = [kept, path](vtkDataObject* data)
    {
      vtkMolecule* step = vtkMolecule::SafeDownCast(data);
      if (!step)
      {
        Fail(path + ": a time step holds no molecule");
      }
      kept->SetInputData(step);
    };
    return;
  }
  vtkDataSet* dataset = vtkDataSet::SafeDownCast(input.Data);
  if (options.Volume)
  {
    AddVolume(input, vtkImageData::SafeDownCast(dataset), renderer, show);
    surfaces = true; // its front
    return;
  }
  vtkSmartPointer<vtkDataSet> shown = Shape(input, dataset, options);
  surfaces = surfaces || HasSurfaces(shown);
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(shown);
  mapper->ScalarVisibilityOff();
  if (!options.ColorBy.empty() &&
    !ColorBy(mapper, shown, options.ColorBy, options.Component, renderer, haveBar,
      options.DirectColors))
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
    ColorBy(mapper, shown, scalars->GetName(), "", renderer, haveBar, options.DirectColors);
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.82, 0.75);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetSpecularPower(20);
  renderer->AddActor(actor);
  vtkSmartPointer<vtkDataSetMapper> kept = mapper.Get();
  const Input* from = &input;
  show = [kept, from, &options](vtkDataObject* data)
  {
    vtkDataSet* step = vtkDataSet::SafeDownCast(data);
    if (!step)
    {
      Fail(from->Path + ": a time step holds no data set");
    }
    vtkSmartPointer<vtkDataSet> stepShown = Shape(*from, step, options);
    vtkDataArray* stepScalars = stepShown->GetPointData()->GetScalars();
    if (stepScalars && (!stepScalars->GetName() || !*stepScalars->GetName()))
    {
      stepScalars->SetName("scalars");
    }
    kept->SetInputData(stepShown);
  };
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
unsigned int RunSeconds = 300; // --time-limit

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
    std::fprintf(stderr,
      "vtkdeferred-render: gave up %s: it took longer than %u s (a damaged file? --time-limit S "
      "allows longer)\n",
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
  std::vector<Input> inputs;
  std::string all;
  for (const std::string& path : options.Inputs)
  {
    Progress("while reading " + path);
    inputs.push_back(Open(path));
    all += (all.empty() ? "" : ", ") + path;
  }
  // The time steps of every input, together.
  std::vector<double> times;
  for (const Input& input : inputs)
  {
    times.insert(times.end(), input.Times.begin(), input.Times.end());
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  if ((options.HasTime || options.Animate) && times.empty())
  {
    Fail(std::string(options.Animate ? "--animate" : "--time") + " does not apply: " + all +
      (inputs.size() > 1 ? " have" : " has") + " no time steps");
  }
  std::vector<double> frameTimes; // --animate's
  if (options.Animate)
  {
    const int n = options.Frames > 0 ? options.Frames : static_cast<int>(times.size());
    for (int k = 0; k < n; ++k)
    {
      const double spread = times.front() + (times.back() - times.front()) * k / std::max(n - 1, 1);
      frameTimes.push_back(options.Frames == 0 ? times[k]
          : n > 1 && k == n - 1                ? times.back()
          : n > 1                              ? spread
                                               : times.front());
    }
  }
  // (within a millionth of the span, as the step picked: times stored as float)
  const double slack = times.empty() ? 0.0 : 1e-6 * (times.back() - times.front());
  if (options.HasTime &&
    (options.Time < times.front() - slack - 1e-12 * std::fabs(times.front()) ||
      options.Time > times.back() + slack + 1e-12 * std::fabs(times.back())))
  {
    Fail("--time " + Number(options.Time) + " is outside the time steps of " + all + " (" +
      Number(times.front()) + " to " + Number(times.back()) + ")");
  }
  auto readAt = [&inputs](double time)
  {
    for (Input& input : inputs)
    {
      if (input.ReadAt)
      {
        Progress("while reading " + input.Path + " at time " + Number(time));
        input.Data = input.ReadAt(time);
      }
    }
  };
  if (options.HasTime)
  {
    readAt(options.Time);
  }
  else if (options.Animate)
  {
    readAt(frameTimes.front());
  }

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.12, 0.13, 0.16);
  renderer->SetBackground2(0.32, 0.34, 0.4);
  renderer->GradientBackgroundOn();
  bool haveBar = false;
  bool surfaces = false;
  std::vector<std::function<void(vtkDataObject*)>> shows(inputs.size());
  for (size_t k = 0; k < inputs.size(); ++k)
  {
    Progress("while preparing " + inputs[k].Path);
    AddData(inputs[k], options, renderer, haveBar, surfaces, shows[k]);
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
  if (!options.NoPipeline)
  {
    renderer->SetPass(pipeline);
  }
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  ViewFlatData(renderer);
  camera->Azimuth(options.Azimuth);
  camera->Elevation(options.Elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();

  Progress("while drawing " + all);
  // Anti-aliasing (asked for, or the pipeline's own in a multisampled window
  // for a frame lit deferred) finishes its first frame in this one Render()
  // (jittered subframes, in any window); a turntable's first frame is drawn
  // once still so that the blur has a previous frame, and an animation's
  // first frame is its first step.
  pipeline->FinishFirstFrameOn();
  window->Render();
  if (options.Turntable == 0 && !options.Animate)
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
  int blurred = 0; // frames of the animation the blur ran on
  for (size_t frame = 0; frame < frameTimes.size(); ++frame)
  {
    if (frame > 0)
    {
      readAt(frameTimes[frame]);
      for (size_t k = 0; k < inputs.size(); ++k)
      {
        if (inputs[k].ReadAt && shows[k])
        {
          shows[k](inputs[k].Data);
        }
      }
      Progress("while drawing " + all + " at time " + Number(frameTimes[frame]));
      renderer->ResetCameraClippingRange();
      window->Render();
      vtkDeferredFrameReport* report = pipeline->GetFrameReport();
      const int blur = report->FindStage("Motion blur");
      blurred += !options.NoPipeline && blur >= 0 && report->GetStageRan(blur) ? 1 : 0;
    }
    WritePNG(window, FrameName(options.Output, static_cast<int>(frame)));
  }
  if (options.Report)
  {
    for (const std::string& note : Notes)
    {
      std::cout << note << "\n";
    }
    if (!frameTimes.empty())
    {
      std::cout << "Time: " << frameTimes.size() << " frames, times " << Number(frameTimes.front())
                << " to " << Number(frameTimes.back()) << " (" << times.size() << " time steps)";
      if (options.MotionBlur)
      {
        std::cout << "; motion blur on " << blurred << " of the " << frameTimes.size() - 1
                  << " frames after the first"
                  << (blurred == 0 ? " (nothing moved between them)" : "");
      }
      std::cout << "\n";
    }
    pipeline->GetFrameReport()->Print(std::cout);
  }
  pipeline->ReleaseGraphicsResources(window);
  return EXIT_SUCCESS;
}

int main(int argc, char* argv[])
{
  const Options options = ParseOptions(argc, argv);
  RunSeconds = static_cast<unsigned int>(options.TimeLimit);
  return Supervise([&options] { return Run(options); });
}
