// Real data: caffeine (caffeine.pdb) through vtkMoleculeMapper, ball and
// stick. Its sphere and stick imposters write their own depth and normals,
// which the G-buffer does not take yet: the pipeline draws the molecule
// forward, exactly as VTK does, and says so (the report lists it as drawn
// forward with no SSAO or blur, and a warning names its mapper once) rather
// than silently leaving the effects out.
#include "vtkMotionBlurTestUtilities.h"

#include "vtkDeferredPipeline.h"
#include "vtkMoleculeMapper.h"
#include "vtkPDBReader.h"
#include "vtkTestErrorObserver.h"

int TestRealDataCaffeine(int, char*[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkPDBReader> reader;
  reader->SetFileName(VTKDEFERRED_DATA_DIR "/caffeine.pdb");
  vtkNew<vtkMoleculeMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort(1)); // port 1: the molecule
  mapper->UseBallAndStickSettings();
  vtkNew<vtkActor> molecule;
  molecule->SetMapper(mapper);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 300, 200);
  renderer->AddActor(molecule);
  renderer->ResetCamera();
  renderer->SetPass(nullptr);
  window->Render();
  const std::vector<unsigned char> forward = vtkDeferredLightingTest::Capture(window);

  vtkNew<vtkDeferredPipeline> pipeline;
  pipeline->SSAOOn();
  vtkNew<vtkTest::ErrorObserver> warnings;
  pipeline->AddObserver(vtkCommand::WarningEvent, warnings);
  renderer->SetPass(pipeline);
  window->Render();
  window->Render();
  const std::vector<unsigned char> picture = vtkDeferredLightingTest::Capture(window);
  vtkDeferredFrameReport* report = pipeline->GetFrameReport();
  const std::string listed = report->GetNumberOfForwardProps() > 0 ? report->GetForwardProp(0) : "";
  std::printf("reported: %s\nwarned: %s\n", listed.c_str(), warnings->GetWarningMessage().c_str());
  check(listed.find("MoleculeMapper") != std::string::npos,
    "the molecule is reported as drawn forward");
  const std::string warned = warnings->GetWarningMessage(); // the warnings, run together
  const size_t first = warned.find("drawn forward");
  check(first != std::string::npos &&
      warned.find("drawn forward", first + 1) == std::string::npos &&
      warned.find("MoleculeMapper") != std::string::npos,
    "a warning names its mapper, once");
  check(vtkMotionBlurTest::MaxDifference(forward, picture) <= 1, "drawn as VTK draws it");
  pipeline->ReleaseGraphicsResources(window);
  return check.ExitCode();
}
