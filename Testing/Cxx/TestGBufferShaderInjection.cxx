// The G-buffer's outputs hang on VTK's own shader tags. If a VTK version
// drops or renames one, this test fails loudly instead of the G-buffer
// silently staying empty. It is the roll call of the README's "held or
// drawn forward" table, on whichever VTK it is built against: each row's
// prop alone in a frame of the pipeline with SSAO (every G-buffer channel a
// frame of it reads), drawn twice (velocity of a second frame). A held row
// must be held (CanHold), drawn into the G-buffer by VTK's own shaders with
// every tag found, and cover pixels of the albedo; a forward row must be
// named in the frame report and still leave its depth; a volume gets its
// front. The printed table is the README's, for this VTK.
#include "vtkDeferredCompatibility.h" // the composite mappers this VTK has
#include "vtkDeferredLightingTestUtilities.h"
#include "vtkDeferredTestOutput.h"
#include "vtkDeferredTestWavelet.h"

#include "vtkAssembly.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCubeSource.h"
#include "vtkDataSetMapper.h"
#include "vtkDeferredPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkElevationFilter.h"
#include "vtkFollower.h"
#include "vtkGBufferShaderInjection.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkGlyph3DMapper.h"
#include "vtkImageActor.h"
#include "vtkImageProperty.h"
#include "vtkImageSlice.h"
#include "vtkImageSliceMapper.h"
#include "vtkMolecule.h"
#include "vtkMoleculeMapper.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPixelBufferObject.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPointGaussianMapper.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPropAssembly.h"
#include "vtkProperty.h"
#include "vtkRTAnalyticSource.h"
#include "vtkShrinkFilter.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"
#include "vtkTextureObject.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

// VTKDEFERRED_TEST_HAVE_RENDERING_LOD / _IMAGE: whether the VTK built
// against has RenderingLOD and RenderingImage (ParaView 5.11's has neither:
// those rows are then left out, and the output says so).
#if VTKDEFERRED_TEST_HAVE_RENDERING_LOD
#include "vtkLODActor.h"
#endif
#if VTKDEFERRED_TEST_HAVE_RENDERING_IMAGE
#include "vtkImageResliceMapper.h"
#endif

#include <functional>
#include <string>
#include <vector>

namespace
{
enum class Kind
{
  Held,
  Forward,
  VolumeFront
};

struct Row
{
  std::string Name;
  Kind Expected;
  std::function<vtkSmartPointer<vtkProp>()> Make;
  bool LeavesDepth = true; // a forward row: its depth is in the G-buffer
  bool Stencil = false;    // drawn in a stencil-capable window
};

vtkSmartPointer<vtkPolyData> Sphere(double radius = 1.0, double x = 0.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetCenter(x, 0, 0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  return sphere->GetOutput();
}

vtkSmartPointer<vtkActor> ActorOf(vtkMapper* mapper, double r = 0.8, double g = 0.6, double b = 0.4)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  return actor;
}

vtkSmartPointer<vtkActor> SphereActor(double x = 0.0)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(Sphere(1.0, x));
  return ActorOf(mapper);
}

vtkSmartPointer<vtkPolyData> Cloud()
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 8; ++i)
  {
    for (int j = 0; j < 8; ++j)
    {
      points->InsertNextPoint(0.3 * i - 1.0, 0.3 * j - 1.0, 0.05 * i);
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

vtkSmartPointer<vtkImageData> Wavelet()
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  wavelet->SetWholeExtent(-10, 10, -10, 10, -10, 10);
  wavelet->Update();
  return wavelet->GetOutput();
}

vtkSmartPointer<vtkMultiBlockDataSet> TwoSpheres()
{
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  blocks->SetBlock(0, Sphere(0.8, -1.0));
  blocks->SetBlock(1, Sphere(0.8, 1.0));
  return blocks;
}

vtkSmartPointer<vtkProp> Volume(bool smart);

std::vector<Row> Rows()
{
  std::vector<Row> rows;
  rows.push_back({ "vtkPolyDataMapper, lit surface", Kind::Held, [] { return SphereActor(); } });
  rows.push_back({ "vtkPolyDataMapper, scalars through a lookup table", Kind::Held,
    []
    {
      vtkNew<vtkElevationFilter> elevation;
      elevation->SetInputData(Sphere());
      elevation->SetLowPoint(0, -1, 0);
      elevation->SetHighPoint(0, 1, 0);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(elevation->GetOutputPort());
      return vtkSmartPointer<vtkProp>(ActorOf(mapper));
    } });
  rows.push_back({ "vtkPolyDataMapper, texture", Kind::Held,
    []
    {
      vtkNew<vtkPlaneSource> plane;
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(plane->GetOutputPort());
      vtkNew<vtkImageData> image;
      image->SetDimensions(4, 4, 1);
      image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
      for (int k = 0; k < 48; ++k)
      {
        static_cast<unsigned char*>(image->GetScalarPointer())[k] =
          static_cast<unsigned char>(((k / 3 + k / 12) % 2) ? 230 : 60);
      }
      vtkNew<vtkTexture> texture;
      texture->SetInputData(image);
      auto actor = ActorOf(mapper, 1, 1, 1);
      actor->SetTexture(texture);
      return vtkSmartPointer<vtkProp>(actor);
    } });
  rows.push_back({ "vtkPolyDataMapper, wide unlit lines (geometry shader)", Kind::Held,
    []
    {
      auto actor = SphereActor();
      actor->GetProperty()->SetRepresentationToWireframe();
      actor->GetProperty()->SetLineWidth(4);
      actor->GetProperty()->LightingOff();
      return vtkSmartPointer<vtkProp>(actor);
    } });
  rows.push_back({ "vtkPolyDataMapper, points", Kind::Held,
    []
    {
      auto actor = SphereActor();
      actor->GetProperty()->SetRepresentationToPoints();
      actor->GetProperty()->SetPointSize(4);
      return vtkSmartPointer<vtkProp>(actor);
    } });
  rows.push_back({ "vtkPolyDataMapper, flat and unlit", Kind::Held,
    []
    {
      auto actor = SphereActor();
      actor->GetProperty()->SetInterpolationToFlat();
      actor->GetProperty()->LightingOff();
      return vtkSmartPointer<vtkProp>(actor);
    } });
  rows.push_back({ "vtkPolyDataMapper, PBR (pre-lit)", Kind::Held,
    []
    {
      auto actor = SphereActor();
      actor->GetProperty()->SetInterpolationToPBR();
      actor->GetProperty()->SetMetallic(0.2);
      actor->GetProperty()->SetRoughness(0.4);
      return vtkSmartPointer<vtkProp>(actor);
    } });
  rows.push_back({ "vtkCompositePolyDataMapper (block colour)", Kind::Held,
    []
    {
      vtkNew<vtkCompositePolyDataMapper> mapper;
      mapper->SetInputDataObject(TwoSpheres());
#if VTKDEFERRED_VTK_HAS_BATCHED_COMPOSITE
      // Block attributes exist on this mapper from 9.3 (its batched delegates).
      vtkNew<vtkCompositeDataDisplayAttributes> attributes;
      mapper->SetCompositeDataDisplayAttributes(attributes);
      const double red[3] = { 0.9, 0.2, 0.2 };
      mapper->SetBlockColor(1, red);
#endif
      return vtkSmartPointer<vtkProp>(ActorOf(mapper));
    } });
#if !VTKDEFERRED_VTK_HAS_BATCHED_COMPOSITE
  rows.push_back({ "vtkCompositePolyDataMapper2 (block colour)", Kind::Held,
    []
    {
      vtkNew<vtkCompositePolyDataMapper2> mapper;
      mapper->SetInputDataObject(TwoSpheres());
      vtkNew<vtkCompositeDataDisplayAttributes> attributes;
      mapper->SetCompositeDataDisplayAttributes(attributes);
      const double red[3] = { 0.9, 0.2, 0.2 };
      mapper->SetBlockColor(1, red);
      return vtkSmartPointer<vtkProp>(ActorOf(mapper));
    } });
#endif
  rows.push_back({ "vtkDataSetMapper (unstructured grid)", Kind::Held,
    []
    {
      vtkNew<vtkShrinkFilter> cells;
      cells->SetInputData(Sphere());
      cells->SetShrinkFactor(0.9);
      vtkNew<vtkDataSetMapper> mapper;
      mapper->SetInputConnection(cells->GetOutputPort());
      return vtkSmartPointer<vtkProp>(ActorOf(mapper));
    } });
  rows.push_back({ "vtkGlyph3DMapper", Kind::Held,
    []
    {
      vtkNew<vtkCubeSource> cube;
      vtkNew<vtkGlyph3DMapper> mapper;
      mapper->SetInputData(Cloud());
      mapper->SetSourceConnection(cube->GetOutputPort());
      mapper->SetScaleFactor(0.2);
      return vtkSmartPointer<vtkProp>(ActorOf(mapper));
    } });
  rows.push_back({ "vtkMoleculeMapper (sphere and stick imposters)", Kind::Held,
    []
    {
      vtkNew<vtkMolecule> molecule;
      vtkAtom o = molecule->AppendAtom(8, 0, 0, 0);
      vtkAtom h1 = molecule->AppendAtom(1, 0.96, 0, 0);
      vtkAtom h2 = molecule->AppendAtom(1, -0.24, 0.93, 0);
      molecule->AppendBond(o, h1, 1);
      molecule->AppendBond(o, h2, 1);
      vtkNew<vtkMoleculeMapper> mapper;
      mapper->SetInputData(molecule);
      mapper->UseBallAndStickSettings();
      return vtkSmartPointer<vtkProp>(ActorOf(mapper));
    } });
  rows.push_back({ "vtkPointGaussianMapper, opaque points", Kind::Held,
    []
    {
      vtkNew<vtkPointGaussianMapper> mapper;
      mapper->SetInputData(Cloud());
      mapper->SetScaleFactor(0.0);
      mapper->EmissiveOff();
      auto actor = ActorOf(mapper);
      actor->GetProperty()->SetPointSize(6);
      return vtkSmartPointer<vtkProp>(actor);
    } });
  rows.push_back({ "vtkPointGaussianMapper, opaque splats (splat shader)", Kind::Held,
    []
    {
      vtkNew<vtkPointGaussianMapper> mapper;
      mapper->SetInputData(Cloud());
      mapper->SetScaleFactor(0.12);
      mapper->EmissiveOff();
      mapper->SetSplatShaderCode("//VTK::Color::Impl\n"
                                 "float dist = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                                 "if (dist > 1.0) { discard; }\n");
      return vtkSmartPointer<vtkProp>(ActorOf(mapper));
    } });
  rows.push_back({ "vtkImageActor (vtkImageSliceMapper)", Kind::Held,
    []
    {
      vtkNew<vtkImageActor> slice;
      slice->GetMapper()->SetInputData(Wavelet());
      slice->SetDisplayExtent(-10, 10, -10, 10, 0, 0);
      slice->GetProperty()->SetColorWindow(200);
      slice->GetProperty()->SetColorLevel(150);
      return vtkSmartPointer<vtkProp>(slice);
    } });
#if VTKDEFERRED_TEST_HAVE_RENDERING_LOD
  rows.push_back({ "vtkLODActor", Kind::Held,
    []
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(Sphere());
      vtkNew<vtkLODActor> actor;
      actor->SetMapper(mapper);
      return vtkSmartPointer<vtkProp>(actor);
    } });
#else
  std::printf("left out: the vtkLODActor row (this VTK has no RenderingLOD)\n");
#endif
  rows.push_back({ "vtkFollower", Kind::Held,
    []
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(Sphere());
      vtkNew<vtkFollower> follower;
      follower->SetMapper(mapper);
      return vtkSmartPointer<vtkProp>(follower);
    } });
  rows.push_back({ "vtkAssembly (its parts)", Kind::Held,
    []
    {
      vtkNew<vtkAssembly> assembly;
      assembly->AddPart(SphereActor(-1.1));
      assembly->AddPart(SphereActor(1.1));
      assembly->RotateZ(20);
      return vtkSmartPointer<vtkProp>(assembly);
    } });
  rows.push_back({ "vtkPropAssembly of actors", Kind::Held,
    []
    {
      vtkNew<vtkPropAssembly> assembly;
      assembly->AddPart(SphereActor(-1.1));
      assembly->AddPart(SphereActor(1.1));
      return vtkSmartPointer<vtkProp>(assembly);
    } });
  rows.push_back({ "vtkPointGaussianMapper, emissive splats", Kind::Forward,
    []
    {
      vtkNew<vtkPointGaussianMapper> mapper;
      mapper->SetInputData(Cloud());
      mapper->SetScaleFactor(0.12);
      mapper->EmissiveOn();
      return vtkSmartPointer<vtkProp>(ActorOf(mapper));
    },
    false }); // VTK adds emissive splats up without writing depth
#if VTKDEFERRED_TEST_HAVE_RENDERING_IMAGE
  rows.push_back({ "vtkImageSlice (vtkImageResliceMapper)", Kind::Forward,
    [] { return vtkSmartPointer<vtkProp>(vtkDeferredTest::WaveletResliceSlice()); } });
#else
  std::printf("left out: the vtkImageResliceMapper row (this VTK has no RenderingImage)\n");
#endif
  rows.push_back(
    { "vtkVolume (vtkSmartVolumeMapper)", Kind::VolumeFront, [] { return Volume(true); } });
  rows.push_back(
    { "vtkVolume (vtkGPUVolumeRayCastMapper)", Kind::VolumeFront, [] { return Volume(false); } });
  // VTK's ray caster takes a depth-stencil copy of the depth there.
  rows.push_back({ "vtkVolume (vtkSmartVolumeMapper), stencil-capable window", Kind::VolumeFront,
    [] { return Volume(true); }, true, true });
  return rows;
}

vtkSmartPointer<vtkProp> Volume(bool smart)
{
  return vtkDeferredTest::WaveletVolume(0.4, smart);
}

// Pixels where the volume front's view depth differs from the background's
// (the first pixel's): where the cast front lies.
int FrontPixels(vtkGBufferVolumeFront* front)
{
  vtkTextureObject* texture = front->GetViewDepthTexture();
  if (!texture || !texture->GetHandle())
  {
    return 0;
  }
  vtkPixelBufferObject* pbo = texture->Download();
  const vtkIdType n = static_cast<vtkIdType>(texture->GetWidth()) * texture->GetHeight();
  const float* depth = static_cast<const float*>(pbo->MapPackedBuffer());
  int count = 0;
  for (vtkIdType k = 0; depth && k < n; ++k)
  {
    count += depth[2 * k] != depth[0] ? 1 : 0;
  }
  pbo->UnmapPackedBuffer();
  pbo->Delete();
  return count;
}

// Pixels whose albedo (diffuse or, unlit, ambient colour) the G-buffer holds.
int AlbedoPixels(vtkGBufferPass* gbuffer)
{
  vtkNew<vtkImageData> albedo;
  if (!gbuffer->ReadChannel(vtkGBufferPass::ALBEDO, albedo))
  {
    return 0;
  }
  vtkDataArray* a = albedo->GetPointData()->GetScalars();
  vtkDataArray* ambient = albedo->GetPointData()->GetArray("Ambient");
  int count = 0;
  for (vtkIdType k = 0; k < a->GetNumberOfTuples(); ++k)
  {
    const double sum = a->GetComponent(k, 0) + a->GetComponent(k, 1) + a->GetComponent(k, 2) +
      ambient->GetComponent(k, 0) + ambient->GetComponent(k, 1) + ambient->GetComponent(k, 2);
    count += sum > 0.02 ? 1 : 0;
  }
  return count;
}
}

int TestGBufferShaderInjection(int, char*[])
{
  vtkGBufferTest::Checker check;

  // The check itself: a shader without the tags is named as such.
  const std::string missing =
    vtkGBufferShaderInjection::GetMissingTags("void main() {}", "void main() {}");
  std::printf("tags missing from a bare shader: %s\n", missing.c_str());
  check(missing.find("//VTK::Light::Impl") != std::string::npos &&
      missing.find("//VTK::Coincident::Impl") != std::string::npos,
    "a shader without VTK's tags is reported");
  check(vtkGBufferShaderInjection::GetMissingTags(
          "void main() {}", "//VTK::Light::Impl\n//VTK::Coincident::Impl\nvoid main() {}")
          .empty(),
    "a shader with the tags passes");

  // VTK's real shaders: the demo scene's variants together first (lit,
  // two-sided, textured, wide unlit lines), with every channel.
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 160, 120);
    vtkDeferredDemo::AddScene(renderer);
    renderer->ResetCamera();
    vtkNew<vtkGBufferPass> gbuffer;
    gbuffer->SetChannels((1 << vtkGBufferPass::NUMBER_OF_CHANNELS) - 1);
    renderer->SetPass(gbuffer);
    window->Render();
    window->Render();
    std::printf("demo scene: draws into the G-buffer %d, shaders missing tags %d\n",
      gbuffer->GetNumberOfGBufferDraws(), gbuffer->GetNumberOfInjectionFailures());
    check(gbuffer->GetNumberOfInjectionFailures() == 0,
      "every VTK shader of the demo scene has the tags the G-buffer needs");
    check(gbuffer->GetNumberOfGBufferDraws() >= 4, "the demo scene is drawn into the G-buffer");
    gbuffer->ReleaseGraphicsResources(window);
  }

  // Then each row of the table alone.
  std::printf("\n%-66s %-9s %6s %8s %8s %8s\n", "prop (VTK " VTK_VERSION ")", "expected", "draws",
    "albedo", "depth", "front");
  for (const Row& row : Rows())
  {
    vtkNew<vtkRenderer> renderer;
    auto window = vtkGBufferTest::MakeWindow(renderer, 160, 120);
    window->SetStencilCapable(row.Stencil ? 1 : 0);
    vtkSmartPointer<vtkProp> prop = row.Make();
    renderer->AddViewProp(prop);
    renderer->GetActiveCamera()->Elevation(15);
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Zoom(1.4);
    vtkNew<vtkDeferredPipeline> pipeline;
    pipeline->SetSSAO(true);
    renderer->SetPass(pipeline);
    window->Render();
    window->Render();
    vtkGBufferPass* gbuffer = pipeline->GetGBufferPass();
    const int draws = gbuffer->GetNumberOfGBufferDraws();
    const int failures = gbuffer->GetNumberOfInjectionFailures();
    const int albedo = AlbedoPixels(gbuffer);
    const int depth = vtkGBufferTest::ForEachCovered(gbuffer, [](int, int, vtkIdType) {});
    vtkDeferredFrameReport* report = pipeline->GetFrameReport();
    const bool listedForward = report->GetNumberOfForwardProps() > 0;
    const int front = report->FindStage("Volume front");
    const bool frontRan = front >= 0 && report->GetStageRan(front);
    const int frontPixels = FrontPixels(pipeline->GetVolumeFront());
    const char* expected = row.Expected == Kind::Held ? "held"
      : row.Expected == Kind::Forward                 ? "forward"
                                                      : "front";
    std::printf("%-66s %-9s %6d %8d %8d %8d%s\n", row.Name.c_str(), expected, draws, albedo, depth,
      frontPixels, failures ? "  MISSING TAGS" : "");
    const std::string what = row.Name + ": ";
    check(failures == 0, (what + "VTK's shaders have every tag").c_str());
    check(vtkDeferredTest::GLErrors(window) == 0, (what + "no GL error").c_str());
    switch (row.Expected)
    {
      case Kind::Held:
        check(vtkGBufferPass::CanHold(prop), (what + "can be held").c_str());
        check(draws > 0, (what + "drawn into the G-buffer").c_str());
        check(albedo > 100, (what + "its albedo is in the G-buffer").c_str());
        check(!listedForward, (what + "not listed as drawn forward").c_str());
        break;
      case Kind::Forward:
        check(!vtkGBufferPass::CanHold(prop), (what + "drawn forward").c_str());
        check(listedForward, (what + "the report lists it as drawn forward").c_str());
        check(albedo == 0, (what + "no albedo of its own").c_str());
        // Forward props leave their depth (vtkGBufferForwardDepth), but
        // for what VTK draws without depth (emissive splats).
        check(row.LeavesDepth ? depth > 100 : depth == 0,
          (what + (row.LeavesDepth ? "its depth is in the G-buffer" : "no depth, as VTK draws it"))
            .c_str());
        break;
      case Kind::VolumeFront:
        check(frontRan, (what + "its front is cast").c_str());
        check(frontPixels > 100, (what + "the front covers the volume").c_str());
        break;
    }
    pipeline->ReleaseGraphicsResources(window);
  }
  return check.ExitCode();
}
