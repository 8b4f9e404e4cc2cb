// Every kind of moving prop is blurred, or the frame report names it. Each
// row's prop alone over a still floor, moved between two frames of the
// pipeline with motion blur: a held prop's second frame must be blurred
// (the report's blur stage ran, GetMotionBlurApplied(), and its pixels
// differ from the same pose drawn sharp); a prop the blur cannot reach must
// be listed in the report as moving and not blurred, with the reason. In a
// single-sampled and in VTK's default (multisampled) window. The props:
// actors turning, a vtkLODActor, a deforming vtkDataSetMapper input
// (vtkWarpVector, as users write it), a moving image slice, a moving
// volume, glyphs, a composite mapper, an assembly; and, drawn forward, a
// reslice-mapper slice and emissive splats. Then: the motion made while
// another pass drew the renderer (SetPass(nullptr) and back) is not blurred
// on the pipeline's next frame; GetMotionBlurApplied(renderer) tells two
// renderers of one window apart.
#include "vtkDeferredTestOutput.h"
#include "vtkDeferredTestWavelet.h"
#include "vtkMotionBlurTestUtilities.h"

#include "vtkAssembly.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositePolyDataMapper.h"
#include "vtkCubeSource.h"
#include "vtkDataSetMapper.h"
#include "vtkDeferredPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkGlyph3DMapper.h"
#include "vtkImageActor.h"
#include "vtkImageProperty.h"
#include "vtkImageResliceMapper.h"
#include "vtkImageSlice.h"
#include "vtkImageSliceMapper.h"
#include "vtkLODActor.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPointGaussianMapper.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkShrinkFilter.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWarpVector.h"

#include <functional>
#include <string>
#include <vector>

namespace
{
struct Row
{
  std::string Name;
  bool Blurred; // false: the report lists it as moving, not blurred
  // Adds the prop to the renderer, returns how to move it (t = 0, 1).
  std::function<std::function<void(double)>(vtkRenderer*)> Add;
};

vtkSmartPointer<vtkPolyData> Sphere(double radius = 1.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  return sphere->GetOutput();
}

vtkSmartPointer<vtkImageData> Wavelet()
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  wavelet->Update();
  return wavelet->GetOutput();
}

vtkSmartPointer<vtkPolyData> Cloud()
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 6; ++i)
  {
    for (int j = 0; j < 6; ++j)
    {
      points->InsertNextPoint(0.35 * i - 0.9, 0.35 * j - 0.9, 0.0);
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

// A textured-looking mapper input (elevation colours) so that moving shows.
vtkSmartPointer<vtkActor> Striped(vtkMapper* mapper)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.6, 0.3);
  actor->GetProperty()->SetRepresentationToSurface();
  actor->GetProperty()->SetInterpolationToFlat();
  return actor;
}

std::function<void(double)> Slide(vtkProp3D* prop, double dx = 0.5)
{
  return [prop, dx](double t) { prop->SetPosition(dx * t, 0, 0); };
}

std::vector<Row> Rows()
{
  std::vector<Row> rows;
  rows.push_back({ "vtkActor, sliding", true,
    [](vtkRenderer* renderer)
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(Sphere());
      auto actor = Striped(mapper);
      renderer->AddActor(actor);
      return Slide(actor);
    } });
  rows.push_back({ "vtkLODActor, sliding", true,
    [](vtkRenderer* renderer)
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(Sphere());
      vtkNew<vtkLODActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.9, 0.6, 0.3);
      renderer->AddActor(actor);
      return Slide(actor);
    } });
  rows.push_back({ "vtkDataSetMapper, sliding", true,
    [](vtkRenderer* renderer)
    {
      vtkNew<vtkShrinkFilter> cells;
      cells->SetInputData(Sphere());
      vtkNew<vtkDataSetMapper> mapper;
      mapper->SetInputConnection(cells->GetOutputPort());
      auto actor = Striped(mapper);
      renderer->AddActor(actor);
      return Slide(actor);
    } });
  rows.push_back({ "vtkDataSetMapper, deformed by vtkWarpVector", true,
    [](vtkRenderer* renderer)
    {
      vtkSmartPointer<vtkPolyData> sphere = Sphere();
      vtkNew<vtkDoubleArray> push;
      push->SetNumberOfComponents(3);
      push->SetName("push");
      for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
      {
        double p[3];
        sphere->GetPoint(i, p);
        const double v[3] = { p[1] > 0 ? 0.8 : 0.0, 0.0, 0.0 }; // the top half slides
        push->InsertNextTuple(v);
      }
      sphere->GetPointData()->SetVectors(push);
      auto warp = vtkSmartPointer<vtkWarpVector>::New();
      warp->SetInputData(sphere);
      vtkNew<vtkDataSetMapper> mapper;
      mapper->SetInputConnection(warp->GetOutputPort());
      renderer->AddActor(Striped(mapper));
      return std::function<void(double)>([warp](double t) { warp->SetScaleFactor(t); });
    } });
  rows.push_back({ "vtkGlyph3DMapper, sliding", true,
    [](vtkRenderer* renderer)
    {
      vtkNew<vtkCubeSource> cube;
      vtkNew<vtkGlyph3DMapper> mapper;
      mapper->SetInputData(Cloud());
      mapper->SetSourceConnection(cube->GetOutputPort());
      mapper->SetScaleFactor(0.25);
      auto actor = Striped(mapper);
      renderer->AddActor(actor);
      return Slide(actor);
    } });
  rows.push_back({ "vtkCompositePolyDataMapper, sliding", true,
    [](vtkRenderer* renderer)
    {
      vtkNew<vtkMultiBlockDataSet> blocks;
      blocks->SetBlock(0, Sphere(0.6));
      vtkNew<vtkCompositePolyDataMapper> mapper;
      mapper->SetInputDataObject(blocks);
      auto actor = Striped(mapper);
      renderer->AddActor(actor);
      return Slide(actor);
    } });
  rows.push_back({ "vtkAssembly, sliding", true,
    [](vtkRenderer* renderer)
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(Sphere(0.6));
      vtkNew<vtkAssembly> assembly;
      assembly->AddPart(Striped(mapper));
      renderer->AddViewProp(assembly);
      return Slide(assembly);
    } });
  rows.push_back({ "vtkImageActor, sliding", true,
    [](vtkRenderer* renderer)
    {
      vtkNew<vtkImageActor> slice;
      slice->GetMapper()->SetInputData(Wavelet());
      slice->SetDisplayExtent(-10, 10, -10, 10, 0, 0);
      slice->GetProperty()->SetColorWindow(200);
      slice->GetProperty()->SetColorLevel(150);
      slice->SetScale(0.1);
      renderer->AddViewProp(slice);
      return Slide(slice);
    } });
  rows.push_back({ "vtkVolume (vtkSmartVolumeMapper), sliding", true,
    [](vtkRenderer* renderer)
    {
      vtkSmartPointer<vtkVolume> volume = vtkDeferredTest::WaveletVolume(0.6);
      volume->SetScale(0.08);
      renderer->AddVolume(volume);
      return Slide(volume);
    } });
  rows.push_back({ "vtkImageSlice (vtkImageResliceMapper), sliding", false,
    [](vtkRenderer* renderer)
    {
      vtkSmartPointer<vtkImageSlice> slice = vtkDeferredTest::WaveletResliceSlice();
      slice->SetScale(0.1);
      renderer->AddViewProp(slice);
      return Slide(slice);
    } });
  rows.push_back({ "vtkPointGaussianMapper, emissive splats, sliding", false,
    [](vtkRenderer* renderer)
    {
      vtkNew<vtkPointGaussianMapper> mapper;
      mapper->SetInputData(Cloud());
      mapper->SetScaleFactor(0.2);
      mapper->EmissiveOn();
      auto actor = Striped(mapper);
      renderer->AddActor(actor);
      return Slide(actor);
    } });
  return rows;
}

// Values of `a` and `b` (RGB) more than 8/255 apart.
int Differing(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  int n = 0;
  for (size_t k = 0; k < a.size() && k < b.size(); ++k)
  {
    n += std::abs(int(a[k]) - int(b[k])) > 8 ? 1 : 0;
  }
  return n;
}

void RunRows(vtkGBufferTest::Checker& check, bool defaultWindow)
{
  std::printf("\n%s window\n%-52s %8s %8s %8s  %s\n",
    defaultWindow ? "VTK's default (multisampled)" : "single-sampled", "moving prop", "blur ran",
    "applied", "blurred", "report");
  for (const Row& row : Rows())
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
    window->SetMultiSamples(
      defaultWindow ? vtkOpenGLRenderWindow::GetGlobalMaximumNumberOfMultiSamples() : 0);
    auto floor = vtkGBufferTest::MakeSquare(0, 0, -3, 30, renderer);
    std::function<void(double)> move = row.Add(renderer);
    renderer->GetActiveCamera()->SetPosition(0, 0, 8);
    renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    renderer->ResetCameraClippingRange(-3, 3, -3, 3, -3.5, 3);

    // The moved pose, sharp: a pipeline without blur.
    vtkNew<vtkDeferredPipeline> sharpPipeline;
    sharpPipeline->SetMaximumForwardLights(0);
    sharpPipeline->AutomaticAntiAliasingOff();
    renderer->SetPass(sharpPipeline);
    move(1.0);
    window->Render();
    const std::vector<unsigned char> sharp = vtkDeferredLightingTest::Capture(window);
    renderer->SetPass(nullptr);
    sharpPipeline->ReleaseGraphicsResources(window);

    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetMaximumForwardLights(0);
    pipeline->AutomaticAntiAliasingOff();
    pipeline->MotionBlurOn();
    renderer->SetPass(pipeline);
    move(0.0);
    window->Render();
    move(1.0);
    window->Render();
    const std::vector<unsigned char> moved = vtkDeferredLightingTest::Capture(window);
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    const bool ran = report->GetStageRan(report->FindStage("Motion blur"));
    const bool applied = pipeline->GetMotionBlurApplied();
    const int blurredValues = Differing(moved, sharp);
    std::string listed;
    for (int i = 0; i < report->GetNumberOfUnblurredProps(); ++i)
    {
      listed += std::string(listed.empty() ? "" : "; ") + report->GetUnblurredProp(i);
    }
    std::printf("%-52s %8d %8d %8d  %s\n", row.Name.c_str(), ran ? 1 : 0, applied ? 1 : 0,
      blurredValues, listed.empty() ? "-" : listed.c_str());
    const std::string what =
      row.Name + (defaultWindow ? " (default window): " : " (single-sampled): ");
    check(vtkDeferredTest::GLErrors(window) == 0, (what + "no GL error").c_str());
    check(
      ran == applied, (what + "the report's blur stage and GetMotionBlurApplied() agree").c_str());
    check(pipeline->GetMotionBlurApplied(renderer) == applied,
      (what + "GetMotionBlurApplied(renderer) says the same").c_str());
    if (row.Blurred)
    {
      check(ran && applied, (what + "blurred, and said so").c_str());
      check(blurredValues > 100, (what + "its pixels are blurred").c_str());
      check(listed.empty(), (what + "not listed as unblurred").c_str());
    }
    else
    {
      check(!applied, (what + "GetMotionBlurApplied() is false").c_str());
      check(!listed.empty() && listed.find("moving, not blurred") != std::string::npos,
        (what + "listed as moving, not blurred, with the reason").c_str());
    }
    renderer->SetPass(nullptr);
    pipeline->ReleaseGraphicsResources(window);
  }
}

void PassSwitch(vtkGBufferTest::Checker& check)
{
  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 200, 150);
  vtkGBufferTest::MakeSquare(0, 0, -3, 30, renderer);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(Sphere());
  auto actor = Striped(mapper);
  renderer->AddActor(actor);
  renderer->GetActiveCamera()->SetPosition(0, 0, 8);
  renderer->ResetCameraClippingRange(-3, 3, -3, 3, -3.5, 3);
  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SetMaximumForwardLights(0);
  pipeline->MotionBlurOn();
  renderer->SetPass(pipeline);
  window->Render();
  renderer->SetPass(nullptr); // VTK draws a frame of its own, in which the actor moved
  actor->SetPosition(0.5, 0, 0);
  window->Render();
  renderer->SetPass(pipeline);
  window->Render();
  std::printf("\nafter SetPass(nullptr) and back: blur applied %d\n",
    pipeline->GetMotionBlurApplied() ? 1 : 0);
  check(!pipeline->GetMotionBlurApplied(),
    "the motion made while another pass drew is not blurred after a pass switch");
  actor->SetPosition(1.0, 0, 0);
  window->Render();
  check(pipeline->GetMotionBlurApplied(), "the next motion is");
  pipeline->ReleaseGraphicsResources(window);

  // Two renderers of one window: one with motion, one still (a mapper and a
  // pipeline of their own: VTK's mappers keep their buffers per window).
  vtkNew<vtkPolyDataMapper> twoMapper;
  twoMapper->SetInputData(Sphere());
  vtkNew<vtkDeferredPipeline> twoPipeline;
  twoPipeline->SetMaximumForwardLights(0);
  twoPipeline->MotionBlurOn();
  vtkNew<vtkRenderer> left;
  vtkNew<vtkRenderer> right;
  left->SetViewport(0, 0, 0.5, 1);
  right->SetViewport(0.5, 0, 1, 1);
  auto two = vtkGBufferTest::MakeWindow(left, 300, 150);
  two->AddRenderer(right);
  vtkNew<vtkActor> moving;
  moving->SetMapper(twoMapper);
  left->AddActor(moving);
  vtkNew<vtkActor> still;
  still->SetMapper(twoMapper);
  right->AddActor(still);
  left->SetPass(twoPipeline);
  right->SetPass(twoPipeline);
  two->Render();
  moving->SetPosition(0.4, 0, 0);
  two->Render();
  std::printf("two renderers: blur applied %d (moving), %d (still)\n",
    twoPipeline->GetMotionBlurApplied(left) ? 1 : 0,
    twoPipeline->GetMotionBlurApplied(right) ? 1 : 0);
  check(twoPipeline->GetMotionBlurApplied(left) && !twoPipeline->GetMotionBlurApplied(right),
    "GetMotionBlurApplied(renderer): per renderer");
  twoPipeline->ReleaseGraphicsResources(two);
}
}

int TestMotionBlurEveryProp(int, char*[])
{
  vtkGBufferTest::Checker check;
  RunRows(check, false);
  RunRows(check, true);
  PassSwitch(check);
  return check.ExitCode();
}
