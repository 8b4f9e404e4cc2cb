// Real data: a multiblock of the gears, the shark and the bunny (STL and
// PLY scans) through vtkCompositePolyDataMapper2, each block its own
// colour: parity, SSAO at the contacts and creases, motion blur as the
// multiblock turns; regression image.
#include "vtkRealDataTestUtilities.h"

#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkSTLReader.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

namespace
{
// A model scaled to `size` and centred at `centre`, with normals.
vtkSmartPointer<vtkPolyData> Place(vtkAlgorithm* reader, double size, const double centre[3])
{
  reader->Update();
  vtkPolyData* data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  const double* b = data->GetBounds();
  const double extent = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkTransform> transform;
  transform->Translate(centre);
  transform->Scale(size / extent, size / extent, size / extent);
  transform->Translate(-0.5 * (b[0] + b[1]), -0.5 * (b[2] + b[3]), -0.5 * (b[4] + b[5]));
  vtkNew<vtkTransformPolyDataFilter> place;
  place->SetInputData(data);
  place->SetTransform(transform);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(place->GetOutputPort());
  normals->Update();
  return normals->GetOutput();
}
}

int TestRealDataMultiblock(int argc, char* argv[])
{
  vtkGBufferTest::Checker check;
  vtkNew<vtkSTLReader> gears;
  gears->SetFileName(VTKDEFERRED_DATA_DIR "/gears.stl");
  vtkNew<vtkSTLReader> shark;
  shark->SetFileName(VTKDEFERRED_DATA_DIR "/Grey_Nurse_Shark.stl");
  vtkNew<vtkPLYReader> bunny;
  bunny->SetFileName(VTKDEFERRED_DATA_DIR "/bunny.ply");
  vtkNew<vtkMultiBlockDataSet> blocks;
  const double centres[3][3] = { { -1.1, 0, 0 }, { 1.0, 0.2, 0 }, { 0, -0.1, 1.0 } };
  blocks->SetBlock(0, Place(gears, 1.6, centres[0]));
  blocks->SetBlock(1, Place(shark, 2.0, centres[1]));
  blocks->SetBlock(2, Place(bunny, 1.2, centres[2]));
  check(blocks->GetNumberOfBlocks() == 3, "three models read");
  vtkNew<vtkCompositePolyDataMapper2> mapper;
  mapper->SetInputDataObject(blocks);
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  mapper->SetCompositeDataDisplayAttributes(attributes);
  const double colours[3][3] = { { 0.7, 0.7, 0.75 }, { 0.55, 0.6, 0.7 }, { 0.85, 0.75, 0.6 } };
  for (unsigned int b = 0; b < 3; ++b)
  {
    mapper->SetBlockColor(b + 1, colours[b]);
  }
  vtkNew<vtkActor> models;
  models->SetMapper(mapper);
  models->GetProperty()->SetSpecular(0.3);

  vtkNew<vtkRenderer> renderer;
  auto window = vtkGBufferTest::MakeWindow(renderer, 400, 300);
  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->AddActor(models);
  renderer->GetActiveCamera()->Elevation(25);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.2);
  renderer->ResetCameraClippingRange();
  const double up[3] = { 0, 1, 0 };
  vtkRealDataTest::CheckScene(
    argc, argv, check, window, renderer, models, 6.0, up, "gears, shark, bunny", 1000);
  return check.ExitCode();
}
