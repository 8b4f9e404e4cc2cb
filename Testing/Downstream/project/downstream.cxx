// A downstream user of the installed vtkDeferred: render a sphere into the
// G-buffer and read its albedo back.
#include <vtkActor.h>
#include <vtkGBufferPass.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <cstdio>
#include <cstdlib>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.25, 0.5, 0.75);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(32, 32);
  window->AddRenderer(renderer);
  vtkNew<vtkGBufferPass> gbuffer;
  renderer->SetPass(gbuffer);
  window->Render();
  vtkNew<vtkImageData> albedo;
  const bool ok = gbuffer->ReadChannel(vtkGBufferPass::ALBEDO, albedo);
  double centre[3] = { 0, 0, 0 };
  if (ok)
  {
    albedo->GetPointData()->GetScalars()->GetTuple(16 * 32 + 16, centre);
  }
  gbuffer->ReleaseGraphicsResources(window);
  std::printf("centre albedo %g %g %g\n", centre[0], centre[1], centre[2]);
  const bool right = ok && std::abs(centre[0] - 0.25) < 1e-3 && std::abs(centre[2] - 0.75) < 1e-3;
  return right ? EXIT_SUCCESS : EXIT_FAILURE;
}
