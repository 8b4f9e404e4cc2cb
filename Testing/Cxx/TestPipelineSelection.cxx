// Picking and selection through vtkDeferredPipeline, in VTK's default
// (multisampled) window with every effect on: a pick renders what VTK's own
// selection renders, and is not a frame.
// - vtkPropPicker at 48 points, vtkRenderedAreaPicker, vtkAreaPicker and the
//   interactor's 'p' pick return what they return with no pass;
// - vtkHardwareSelector's cell and point selections give the same (prop,
//   block, id) sets, for each prop kind the G-buffer holds (poly data, a
//   composite mapper's blocks, glyphs, point Gaussians, a molecule, an image
//   slice, a volume);
// - the report of a pick says "Selection" ran, and nothing else;
// - histories are untouched: with a turning mesh, the frame after 50 picks
//   equals, within 1/255, the same frame of a twin window that did not pick;
// - no "Too many props", no VTK error, no GL error (the watch, and Mesa's
//   own messages: ctest runs this test with MESA_DEBUG=1 and fails on them).
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkDeferredTestOutput.h"
#include "vtkDeferredTestWavelet.h"
#include "vtkGBufferTestUtilities.h"
#include "vtkMotionBlurTestUtilities.h"
#include "vtkRealDataScenes.h"

#include "vtkAreaPicker.h"
#include "vtkCompositeDataSet.h"
#include "vtkDeferredCompatibility.h"
#include "vtkDeferredCompositedEffects.h"
#include "vtkDeferredLightingPass.h"
#include "vtkDeferredPipeline.h"
#include "vtkDeferredSSAOPass.h"
#include "vtkGBufferPass.h"
#include "vtkRadiusMotionBlurPass.h"
#include "vtkGlyph3DMapper.h"
#include "vtkHardwareSelector.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkImageProperty.h"
#include "vtkImageSlice.h"
#include "vtkImageSliceMapper.h"
#include "vtkInformation.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointGaussianMapper.h"
#include "vtkPointSource.h"
#include "vtkProp3DCollection.h"
#include "vtkPropPicker.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderedAreaPicker.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkSphereSource.h"
#include "vtkConeSource.h"

#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace
{
const int Width = 400;
const int Height = 300;

struct Kind
{
  std::string Name;
  vtkSmartPointer<vtkProp3D> Prop;
};

vtkSmartPointer<vtkPolyData> SpherePoly(double radius, double x, double y)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetCenter(x, y, 0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  return sphere->GetOutput();
}

/// One prop of each kind the G-buffer holds, in a 4 x 2 grid of cells of
/// size 1 centred on (0, 0), over a floor.
std::vector<Kind> AddScene(vtkRenderer* renderer)
{
  std::vector<Kind> kinds;
  const auto at = [](int column, int row, double* c)
  {
    c[0] = -1.5 + column;
    c[1] = 0.5 - row;
    c[2] = 0.0;
  };
  double c[3];

  at(0, 0, c);
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/bunny.ply");
  vtkNew<vtkPolyDataMapper> bunnyMapper;
  bunnyMapper->SetInputData(vtkRealDataScenes::Place(reader, 0.9, c));
  vtkNew<vtkActor> bunny;
  bunny->SetMapper(bunnyMapper);
  kinds.push_back({ "poly data (the bunny)", bunny });

  at(1, 0, c);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, SpherePoly(0.22, c[0] - 0.2, c[1]));
  blocks->SetBlock(1, SpherePoly(0.22, c[0] + 0.2, c[1]));
  vtkNew<vtkDeferredCompatibility::OpenGLCompositePolyDataMapper> compositeMapper;
  compositeMapper->SetInputDataObject(blocks);
  vtkNew<vtkActor> composite;
  composite->SetMapper(compositeMapper);
  kinds.push_back({ "composite blocks", composite });

  at(2, 0, c);
  vtkNew<vtkPointSource> cloud;
  cloud->SetCenter(c);
  cloud->SetRadius(0.35);
  cloud->SetNumberOfPoints(12);
  vtkNew<vtkMinimalStandardRandomSequence> random; // the same points in every scene
  random->SetSeed(7);
  cloud->SetRandomSequence(random);
  cloud->Update();
  vtkNew<vtkConeSource> cone;
  vtkNew<vtkGlyph3DMapper> glyphMapper;
  glyphMapper->SetInputConnection(cloud->GetOutputPort());
  glyphMapper->SetSourceConnection(cone->GetOutputPort());
  glyphMapper->SetScaleFactor(0.18);
  vtkNew<vtkActor> glyphs;
  glyphs->SetMapper(glyphMapper);
  kinds.push_back({ "glyphs", glyphs });

  at(3, 0, c);
  vtkNew<vtkPointSource> splatCloud;
  splatCloud->SetCenter(c);
  splatCloud->SetRadius(0.35);
  splatCloud->SetNumberOfPoints(40);
  splatCloud->SetRandomSequence(random);
  vtkNew<vtkPointGaussianMapper> splatMapper;
  splatMapper->SetInputConnection(splatCloud->GetOutputPort());
  splatMapper->SetScaleFactor(0.06);
  splatMapper->EmissiveOff();
  vtkNew<vtkActor> splats;
  splats->SetMapper(splatMapper);
  kinds.push_back({ "point Gaussians", splats });

  at(0, 1, c);
  vtkNew<vtkPDBReader> pdb;
  pdb->SetFileName(VTKDEFERRED_DATA_DIR "/caffeine.pdb");
  pdb->Update();
  vtkNew<vtkMoleculeMapper> moleculeMapper;
  moleculeMapper->SetInputConnection(pdb->GetOutputPort(1));
  moleculeMapper->UseBallAndStickSettings();
  vtkNew<vtkActor> molecule;
  molecule->SetMapper(moleculeMapper);
  const double* mb = molecule->GetBounds();
  const double extent = std::max(mb[1] - mb[0], mb[3] - mb[2]);
  molecule->SetScale(0.9 / extent);
  molecule->SetPosition(c[0] - 0.5 * (mb[0] + mb[1]) * 0.9 / extent,
    c[1] - 0.5 * (mb[2] + mb[3]) * 0.9 / extent, -0.5 * (mb[4] + mb[5]) * 0.9 / extent);
  kinds.push_back({ "molecule", molecule });

  at(1, 1, c);
  vtkNew<vtkImageData> image;
  image->SetDimensions(9, 9, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int j = 0; j < 9; ++j)
  {
    for (int i = 0; i < 9; ++i)
    {
      *static_cast<unsigned char*>(image->GetScalarPointer(i, j, 0)) =
        static_cast<unsigned char>(((i + j) % 2) ? 220 : 60);
    }
  }
  vtkNew<vtkImageSliceMapper> sliceMapper;
  sliceMapper->SetInputData(image);
  vtkNew<vtkImageSlice> slice;
  slice->SetMapper(sliceMapper);
  slice->GetProperty()->SetColorWindow(255);
  slice->GetProperty()->SetColorLevel(127);
  slice->SetScale(0.1);
  slice->SetPosition(c[0] - 0.4, c[1] - 0.4, 0.0);
  kinds.push_back({ "image slice", slice });

  at(2, 1, c);
  vtkSmartPointer<vtkVolume> volume = vtkDeferredTest::WaveletVolume(0.8, false);
  volume->SetScale(0.04);
  volume->SetPosition(c);
  kinds.push_back({ "volume", volume });

  for (const Kind& kind : kinds)
  {
    renderer->AddViewProp(kind.Prop);
  }
  auto floor = vtkGBufferTest::MakeSquare(0, 0, -0.6, 6, renderer);
  kinds.push_back({ "floor", floor });
  renderer->SetBackground(0.32, 0.34, 0.43);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.4, -0.8, 4.2);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();
  return kinds;
}

using Entry = std::tuple<vtkProp*, int, vtkIdType>; // prop, block, id
using Entries = std::set<Entry>;

Entries Select(vtkRenderer* renderer, int association, int x0, int y0, int x1, int y1)
{
  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(renderer);
  selector->SetFieldAssociation(association);
  selector->SetArea(x0, y0, x1, y1);
  vtkSmartPointer<vtkSelection> selection;
  selection.TakeReference(selector->Select());
  Entries entries;
  for (unsigned int n = 0; selection && n < selection->GetNumberOfNodes(); ++n)
  {
    vtkSelectionNode* node = selection->GetNode(n);
    vtkInformation* properties = node->GetProperties();
    vtkProp* prop = vtkProp::SafeDownCast(properties->Get(vtkSelectionNode::PROP()));
    const int block = properties->Has(vtkSelectionNode::COMPOSITE_INDEX())
      ? properties->Get(vtkSelectionNode::COMPOSITE_INDEX())
      : -1;
    vtkIdTypeArray* ids = vtkIdTypeArray::SafeDownCast(node->GetSelectionList());
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
    {
      entries.insert(Entry(prop, block, ids->GetValue(i)));
    }
    if (!ids || ids->GetNumberOfTuples() == 0)
    {
      entries.insert(Entry(prop, block, -1));
    }
  }
  return entries;
}

std::set<vtkProp*> Props(vtkProp3DCollection* props)
{
  std::set<vtkProp*> found;
  props->InitTraversal();
  while (vtkProp3D* prop = props->GetNextProp3D())
  {
    found.insert(prop);
  }
  return found;
}

/// What every query returns in the renderer as it is now.
struct Answers
{
  std::vector<vtkProp*> Picks;            // vtkPropPicker at 48 points
  std::vector<vtkProp*> InteractorPicks;  // the interactor's 'p', at 8 of them
  Entries Cells, Points;                  // the whole window
  std::set<vtkProp*> RenderedArea, Area;  // the left half
};

std::vector<std::pair<int, int>> PickPoints()
{
  std::vector<std::pair<int, int>> points;
  for (int j = 0; j < 6; ++j)
  {
    for (int i = 0; i < 8; ++i)
    {
      points.emplace_back((2 * i + 1) * Width / 16, (2 * j + 1) * Height / 12);
    }
  }
  return points;
}

Answers Ask(vtkRenderWindow* window, vtkRenderer* renderer, vtkRenderWindowInteractor* iren)
{
  Answers a;
  vtkNew<vtkPropPicker> picker;
  for (const auto& p : PickPoints())
  {
    picker->Pick(p.first, p.second, 0.0, renderer);
    a.Picks.push_back(picker->GetViewProp());
  }
  // As a user does: a click in the window (the style finds its renderer
  // there), then the 'p' key over the point.
  const std::vector<std::pair<int, int>> points = PickPoints();
  for (size_t k = 0; k < points.size(); k += 6)
  {
    iren->SetEventInformation(points[k].first, points[k].second, 0, 0, 0, 0, nullptr);
    iren->InvokeEvent(vtkCommand::LeftButtonPressEvent);
    iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
    iren->SetEventInformation(points[k].first, points[k].second, 0, 0, 'p', 0, "p");
    iren->InvokeEvent(vtkCommand::CharEvent);
    auto* interactorPicker = vtkAbstractPropPicker::SafeDownCast(iren->GetPicker());
    a.InteractorPicks.push_back(interactorPicker ? interactorPicker->GetViewProp() : nullptr);
  }
  a.Cells = Select(renderer, vtkDataObject::FIELD_ASSOCIATION_CELLS, 0, 0, Width - 1, Height - 1);
  a.Points =
    Select(renderer, vtkDataObject::FIELD_ASSOCIATION_POINTS, 0, 0, Width - 1, Height - 1);
  vtkNew<vtkRenderedAreaPicker> renderedArea;
  renderedArea->AreaPick(0, 0, Width / 2, Height - 1, renderer);
  a.RenderedArea = Props(renderedArea->GetProp3Ds());
  vtkNew<vtkAreaPicker> area;
  area->AreaPick(0, 0, Width / 2, Height - 1, renderer);
  a.Area = Props(area->GetProp3Ds());
  (void)window;
  return a;
}

int Count(const Entries& entries, vtkProp* prop)
{
  int n = 0;
  for (const Entry& e : entries)
  {
    n += std::get<0>(e) == prop ? 1 : 0;
  }
  return n;
}

vtkSmartPointer<vtkRenderWindow> DefaultWindow(vtkRenderer* renderer)
{
  auto window = vtkGBufferTest::MakeWindow(renderer, Width, Height);
  window->SetMultiSamples(vtkOpenGLRenderWindow::GetGlobalMaximumNumberOfMultiSamples());
  return window;
}

void EveryEffect(vtkDeferredPipeline* pipeline)
{
  pipeline->SSAOOn();
  pipeline->AntiAliasingOn();
  pipeline->MotionBlurOn();
  pipeline->EyeDomeLightingOn();
  pipeline->OutlinesOn();
}

void CompareQueries(vtkGBufferTest::Checker& check, vtkDeferredTest::CountingOutputWindow* output)
{
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer);
  std::printf("window samples: %d\n", window->GetMultiSamples());
  const std::vector<Kind> kinds = AddScene(renderer);
  vtkNew<vtkRenderWindowInteractor> iren;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  iren->SetRenderWindow(window);
  iren->SetInteractorStyle(style);
  window->Render();
  const Answers vtk = Ask(window, renderer, iren);

  vtkNew<vtkDeferredPipeline> pipeline;
  EveryEffect(pipeline);
  renderer->SetPass(pipeline);
  window->Render();
  window->Render();
  const Answers ours = Ask(window, renderer, iren);

  int mismatches = 0;
  int hits = 0;
  for (size_t k = 0; k < vtk.Picks.size(); ++k)
  {
    mismatches += vtk.Picks[k] != ours.Picks[k] ? 1 : 0;
    hits += vtk.Picks[k] ? 1 : 0;
  }
  std::printf("vtkPropPicker: %d of %zu points differ (%d hit a prop with no pass)\n", mismatches,
    vtk.Picks.size(), hits);
  check(mismatches == 0 && hits > 24, "vtkPropPicker: the same prop at all 48 points");
  int interactorHits = 0;
  for (vtkProp* prop : vtk.InteractorPicks)
  {
    interactorHits += prop ? 1 : 0;
  }
  std::printf("the interactor's 'p': %d of %zu points hit a prop with no pass\n", interactorHits,
    vtk.InteractorPicks.size());
  check(vtk.InteractorPicks == ours.InteractorPicks && interactorHits > 4,
    "the interactor's pick: the same props");
  check(vtk.RenderedArea == ours.RenderedArea && !vtk.RenderedArea.empty(),
    "vtkRenderedAreaPicker: the same props");
  check(vtk.Area == ours.Area && !vtk.Area.empty(), "vtkAreaPicker: the same props");

  std::printf("%-24s %12s %12s %12s %12s\n", "prop", "cells (VTK)", "cells", "points (VTK)",
    "points");
  for (const Kind& kind : kinds)
  {
    std::printf("%-24s %12d %12d %12d %12d\n", kind.Name.c_str(), Count(vtk.Cells, kind.Prop),
      Count(ours.Cells, kind.Prop), Count(vtk.Points, kind.Prop), Count(ours.Points, kind.Prop));
    check(Count(vtk.Cells, kind.Prop) == Count(ours.Cells, kind.Prop),
      (kind.Name + ": as many cells as VTK selects").c_str());
  }
  check(vtk.Cells == ours.Cells && vtk.Cells.size() > 100,
    "cell selection: the same (prop, block, cell) set");
  check(vtk.Points == ours.Points && vtk.Points.size() > 100,
    "point selection: the same (prop, block, point) set");

  // The report of a pick.
  vtkNew<vtkPropPicker> picker;
  picker->Pick(Width / 2, Height / 2, 0.0, renderer);
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  check(report->GetNumberOfStages() == 1 && std::string(report->GetStageName(0)) == "Selection" &&
      report->GetStageRan(0),
    "the report of a pick: Selection ran, nothing else");
  std::printf("report of a pick: %s: %s\n", report->GetNumberOfStages() ? report->GetStageName(0) : "-",
    report->GetNumberOfStages() ? report->GetStageNote(0) : "-");
  check(report->GetAllocatedBytes() > 0, "the report of a pick keeps the bytes the frame holds");
  window->Render();
  check(report->GetNumberOfStages() > 1, "the next frame's report is a frame's");

  check(vtkDeferredTest::GLErrors(window) == 0, "no GL error");
  check(output->Count("Too many props") == 0, "no \"Too many props\"");
}

/// The passes that can be the renderer's pass on their own, and the
/// composited effects over a pipeline: picks and cell selections as with no
/// pass.
void ComparePasses(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = DefaultWindow(renderer);
  AddScene(renderer);
  window->Render();
  vtkNew<vtkPropPicker> picker;
  const auto ask = [&]()
  {
    std::vector<vtkProp*> picks;
    for (const auto& p : PickPoints())
    {
      picker->Pick(p.first, p.second, 0.0, renderer);
      picks.push_back(picker->GetViewProp());
    }
    return std::make_pair(picks,
      Select(renderer, vtkDataObject::FIELD_ASSOCIATION_CELLS, 0, 0, Width - 1, Height - 1));
  };
  const auto vtk = ask();

  vtkNew<vtkGBufferPass> gbuffer;
  vtkNew<vtkDeferredLightingPass> lighting;
  vtkNew<vtkDeferredSSAOPass> ssao;
  vtkNew<vtkRadiusMotionBlurPass> blur;
  vtkNew<vtkRenderStepsPass> steps;
  blur->SetDelegatePass(steps);
  vtkNew<vtkDeferredPipeline> delegate;
  vtkNew<vtkDeferredCompositedEffects> effects;
  effects->SetDelegatePass(delegate);
  effects->SSAOOn();
  effects->EyeDomeLightingOn();
  const std::vector<std::pair<const char*, vtkRenderPass*>> passes = { { "vtkGBufferPass", gbuffer },
    { "vtkDeferredLightingPass", lighting }, { "vtkDeferredSSAOPass", ssao },
    { "vtkRadiusMotionBlurPass", blur }, { "vtkDeferredCompositedEffects", effects } };
  for (const auto& pass : passes)
  {
    renderer->SetPass(pass.second);
    window->Render();
    window->Render();
    const auto ours = ask();
    std::printf("%s on its own: picks %s, %zu of %zu selected cells\n", pass.first,
      ours.first == vtk.first ? "the same" : "differ", ours.second.size(), vtk.second.size());
    check(ours.first == vtk.first && ours.second == vtk.second,
      (std::string(pass.first) + " on its own: the same picks and cells").c_str());
    renderer->SetPass(nullptr);
    pass.second->ReleaseGraphicsResources(window);
  }
  check(vtkDeferredTest::GLErrors(window) == 0, "the passes on their own: no GL error");
}

/// Frames of a turning bunny with every effect; `picks` between frames 6
/// and 7 (prop picks, and cell and point selections); the last frame.
std::vector<unsigned char> Turning(int picks, vtkSmartPointer<vtkRenderWindow>& keep)
{
  vtkNew<vtkRenderer> renderer;
  keep = DefaultWindow(renderer);
  std::vector<Kind> kinds = AddScene(renderer);
  vtkNew<vtkDeferredPipeline> pipeline;
  EveryEffect(pipeline);
  renderer->SetPass(pipeline);
  vtkProp3D* bunny = kinds[0].Prop;
  const double* b = bunny->GetBounds();
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  bunny->SetOrigin(centre[0], centre[1], centre[2]);
  for (int frame = 0; frame < 8; ++frame)
  {
    bunny->RotateY(3.0);
    keep->Render();
    if (frame == 6)
    {
      vtkNew<vtkPropPicker> picker;
      const std::vector<std::pair<int, int>> points = PickPoints();
      for (int k = 0; k < picks; ++k)
      {
        if (k % 10 == 9)
        {
          Select(renderer, k % 20 == 9 ? vtkDataObject::FIELD_ASSOCIATION_CELLS
                                       : vtkDataObject::FIELD_ASSOCIATION_POINTS,
            0, 0, Width / 2, Height / 2);
        }
        else
        {
          picker->Pick(points[k % points.size()].first, points[k % points.size()].second, 0.0,
            renderer);
        }
      }
    }
  }
  std::vector<unsigned char> last = vtkDeferredLightingTest::Capture(keep);
  return last;
}
}

int TestPipelineSelection(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkDeferredTest::CountingOutputWindow> output;
  vtkDeferredTest::ScopedOutputWindow scoped(output);

  CompareQueries(check, output);
  ComparePasses(check);

  vtkSmartPointer<vtkRenderWindow> windowA, windowB;
  const std::vector<unsigned char> picked = Turning(50, windowA);
  const std::vector<unsigned char> unpicked = Turning(0, windowB);
  int differing = 0;
  const int worst = vtkMotionBlurTest::MaxDifference(picked, unpicked, &differing);
  std::printf("after 50 picks: %d/255 from the frame of a twin that did not pick (%d values)\n",
    worst, differing);
  check(worst <= 1, "histories untouched: the frame after 50 picks within 1/255 of no picks");
  check(vtkDeferredTest::GLErrors(windowA) == 0 && vtkDeferredTest::GLErrors(windowB) == 0,
    "turning: no GL error");

  std::printf("VTK errors %d, warnings %d\n", output->Errors, output->Warnings);
  check(output->Warnings == output->Count("is drawn forward"),
    "no warning but the point Gaussians' (drawn forward, as the report says)");
  check(output->Errors == 0, "no VTK error");
  check(output->Count("Too many props") == 0, "no \"Too many props\"");
  return check.ExitCode();
}
