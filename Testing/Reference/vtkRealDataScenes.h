// vtkRealDataScenes.h: the real-data scenes the tests and the benchmarks
// share (files copied from ../shared/data into Testing/Data): each adds its
// props to a renderer (already in its window), sets the camera, and names
// the prop that turns in the motion blur checks and about which axis.
#ifndef vtkRealDataScenes_h
#define vtkRealDataScenes_h

#include "vtkActor.h"
#include "vtkArrowSource.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkContourFilter.h"
#include "vtkDEMReader.h"
#include "vtkDataSetMapper.h"
#include "vtkDeferredCompatibility.h" // VTK's OpenGL composite mapper
#include "vtkExodusIIReader.h"
#include "vtkGlyph3DMapper.h"
#include "vtkImageData.h"
#include "vtkImageDataGeometryFilter.h"
#include "vtkLookupTable.h"
#include "vtkMaskPoints.h"
#include "vtkMoleculeMapper.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOutlineFilter.h"
#include "vtkPDBReader.h"
#include "vtkPLYReader.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProp3D.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkStructuredPoints.h"
#include "vtkStructuredPointsReader.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWarpScalar.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <string>

namespace vtkRealDataScenes
{
struct Scene
{
  vtkSmartPointer<vtkProp3D> Turning; // the prop the motion blur checks turn
  double Axis[3] = { 0, 0, 1 };       // about this axis through its centre
  bool Read = true;                   // every file was read
};

// A model scaled to `size` and centred at `centre`, with normals.
inline vtkSmartPointer<vtkPolyData> Place(vtkAlgorithm* reader, double size, const double centre[3])
{
  reader->Update();
  vtkPolyData* data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  const double* b = data->GetBounds();
  const double extent = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkTransform> transform;
  transform->Translate(centre);
  transform->Scale(size / extent, size / extent, size / extent);
  transform->Translate(-0.5 * (b[0] + b[1]), -0.5 * (b[2] + b[3]), -0.5 * (b[4] + b[5]));
  vtkNew<vtkTransformFilter> place;
  place->SetInputData(data);
  place->SetTransform(transform);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(place->GetOutputPort());
  normals->Update();
  return normals->GetOutput();
}

/// The Stanford bunny (bunny.ply, 69,451 scanned triangles) on a floor.
inline Scene AddBunny(vtkRenderer* renderer, const std::string& data)
{
  Scene scene;
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName((data + "/bunny.ply").c_str());
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->Update();
  scene.Read = scene.Read && (normals->GetOutput()->GetNumberOfPolys() > 60000);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkActor> bunny;
  bunny->SetMapper(mapper);
  bunny->GetProperty()->SetColor(0.85, 0.75, 0.6);
  bunny->GetProperty()->SetSpecular(0.3);
  bunny->GetProperty()->SetSpecularPower(20);
  const double* b = normals->GetOutput()->GetBounds();
  // A floor under it, facing up.
  const double cx = 0.5 * (b[0] + b[1]);
  const double cz = 0.5 * (b[4] + b[5]);
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(cx - 0.2, b[2], cz - 0.2);
  plane->SetPoint1(cx - 0.2, b[2], cz + 0.2);
  plane->SetPoint2(cx + 0.2, b[2], cz - 0.2);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> floor;
  floor->SetMapper(floorMapper);
  floor->GetProperty()->SetColor(0.6, 0.65, 0.7);

  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->AddActor(bunny);
  renderer->AddActor(floor);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.4);
  scene.Turning = bunny;
  const double axis[3] = { 0, 1, 0 };
  std::copy(axis, axis + 3, scene.Axis);
  return scene;
}

/// The crushed can (can.vtu, an unstructured grid of a crash simulation)
/// through vtkDataSetMapper, coloured by its displacement, with edges.
inline Scene AddCan(vtkRenderer* renderer, const std::string& data)
{
  Scene scene;
  vtkExodusIIReader::GLOBAL_TEMPORAL_VARIABLE(); // the file's Exodus keys, known to its reader
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((data + "/can.vtu").c_str());
  reader->Update();
  scene.Read = scene.Read && (reader->GetOutput()->GetNumberOfCells() > 1000);
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("DISPL");
  double range[2];
  reader->GetOutput()->GetPointData()->GetArray("DISPL")->GetRange(range, -1); // magnitude
  vtkNew<vtkLookupTable> lut;
  lut->SetVectorModeToMagnitude();
  lut->SetHueRange(0.66, 0.0);
  lut->SetTableRange(range);
  lut->Build();
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> can;
  can->SetMapper(mapper);
  can->GetProperty()->EdgeVisibilityOn();
  can->GetProperty()->SetEdgeColor(0.2, 0.2, 0.25);
  can->GetProperty()->SetSpecular(0.3);

  renderer->AddActor(can);
  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->GetActiveCamera()->Elevation(30);
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);

  scene.Turning = can;
  const double axis[3] = { 0, 0, 1 };
  std::copy(axis, axis + 3, scene.Axis);
  return scene;
}

/// The carotid (carotid.vtk, blood flow): an isosurface coloured through a
/// lookup table, the outline, vtkGlyph3DMapper arrows of the flow, the volume.
inline Scene AddCarotid(vtkRenderer* renderer, const std::string& data)
{
  Scene scene;
  vtkNew<vtkStructuredPointsReader> reader;
  reader->SetFileName((data + "/carotid.vtk").c_str());
  reader->Update();
  double range[2];
  reader->GetOutput()->GetScalarRange(range);
  scene.Read = scene.Read && (reader->GetOutput()->GetNumberOfPoints() == 76 * 49 * 45);

  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(reader->GetOutputPort());
  contour->SetValue(0, range[0] + 0.35 * (range[1] - range[0]));
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.66, 0.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> isoMapper;
  isoMapper->SetInputConnection(contour->GetOutputPort());
  isoMapper->SetLookupTable(lut);
  isoMapper->SetScalarRange(range);
  vtkNew<vtkActor> isosurface;
  isosurface->SetMapper(isoMapper);
  isosurface->GetProperty()->SetOpacity(1.0);

  vtkNew<vtkOutlineFilter> outline;
  outline->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> box;
  box->SetMapper(outlineMapper);
  box->GetProperty()->SetColor(1, 1, 1);

  vtkNew<vtkMaskPoints> mask;
  mask->SetInputConnection(reader->GetOutputPort());
  mask->SetOnRatio(331);
  mask->RandomModeOff();
  vtkNew<vtkArrowSource> arrow;
  vtkNew<vtkGlyph3DMapper> glyphMapper;
  glyphMapper->SetInputConnection(mask->GetOutputPort());
  glyphMapper->SetSourceConnection(arrow->GetOutputPort());
  glyphMapper->SetOrientationArray("vectors");
  glyphMapper->SetScaleFactor(7.0);
  glyphMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> arrows;
  arrows->SetMapper(glyphMapper);
  arrows->GetProperty()->SetColor(0.95, 0.85, 0.5);

  vtkNew<vtkSmartVolumeMapper> volumeMapper;
  volumeMapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 0.08);
  vtkNew<vtkColorTransferFunction> colors;
  colors->AddRGBPoint(range[0], 0.2, 0.2, 0.8);
  colors->AddRGBPoint(range[1], 1.0, 0.3, 0.2);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(volumeMapper);
  volume->GetProperty()->SetScalarOpacity(opacity);
  volume->GetProperty()->SetColor(colors);

  renderer->SetBackground(0.32, 0.34, 0.43);
  for (vtkActor* actor : { isosurface.Get(), box.Get(), arrows.Get() })
  {
    renderer->AddActor(actor);
  }
  renderer->AddVolume(volume);
  renderer->GetActiveCamera()->Elevation(-60);
  renderer->GetActiveCamera()->Azimuth(20);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();

  scene.Turning = isosurface;
  const double axis[3] = { 0, 0, 1 };
  std::copy(axis, axis + 3, scene.Axis);
  return scene;
}

/// Mount St. Helens (SainteHelens.dem) warped by its elevation, coloured
/// through a lookup table, with a scalar bar and a text overlay.
inline Scene AddStHelens(vtkRenderer* renderer, const std::string& data)
{
  Scene scene;
  vtkNew<vtkDEMReader> reader;
  reader->SetFileName((data + "/SainteHelens.dem").c_str());
  reader->Update();
  double range[2];
  reader->GetOutput()->GetScalarRange(range);
  scene.Read = scene.Read && (range[1] > range[0]);
  vtkNew<vtkImageDataGeometryFilter> surface;
  surface->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkWarpScalar> warp;
  warp->SetInputConnection(surface->GetOutputPort());
  warp->SetScaleFactor(2.0);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(warp->GetOutputPort());
  normals->SetFeatureAngle(60.0);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.6, 0.0);
  lut->SetSaturationRange(1.0, 0.0);
  lut->SetValueRange(0.5, 1.0);
  lut->SetTableRange(range);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(range);
  vtkNew<vtkActor> terrain;
  terrain->SetMapper(mapper);

  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->AddActor(terrain);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("m");
  bar->SetNumberOfLabels(3);
  bar->SetPosition(0.86, 0.1);
  bar->SetWidth(0.12);
  bar->SetHeight(0.8);
  renderer->AddViewProp(bar);
  vtkNew<vtkTextActor> text;
  text->SetInput("Mount St. Helens");
  text->GetTextProperty()->SetFontSize(16);
  text->SetPosition(8, 8);
  renderer->AddViewProp(text);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Elevation(-55);
  renderer->ResetCamera();
  camera->Zoom(1.3);
  renderer->ResetCameraClippingRange();
  scene.Turning = terrain;
  const double axis[3] = { 0, 0, 1 };
  std::copy(axis, axis + 3, scene.Axis);
  return scene;
}

/// The gears (gears.stl, a housing with nine gears: many edges and thin
/// teeth, what anti-aliasing is measured on), still, seen from above.
inline Scene AddGears(vtkRenderer* renderer, const std::string& data)
{
  Scene scene;
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName((data + "/gears.stl").c_str());
  reader->Update();
  scene.Read = reader->GetOutput()->GetNumberOfCells() > 0;
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->SetFeatureAngle(40);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkActor> gears;
  gears->SetMapper(mapper);
  gears->GetProperty()->SetColor(0.85, 0.8, 0.7);
  gears->GetProperty()->SetSpecular(0.3);
  gears->GetProperty()->SetSpecularPower(30);
  renderer->AddActor(gears);
  renderer->SetBackground(0.15, 0.16, 0.2);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35);
  renderer->GetActiveCamera()->Azimuth(20);
  renderer->GetActiveCamera()->Zoom(1.3);
  renderer->ResetCameraClippingRange();
  scene.Turning = gears;
  return scene;
}

/// The gears, the shark and the bunny as one multiblock through
/// VTK's OpenGL composite mapper (vtkCompositePolyDataMapper2 up to 9.2,
/// vtkCompositePolyDataMapper from 9.3), each block its own colour.
inline Scene AddMultiblock(vtkRenderer* renderer, const std::string& data)
{
  Scene scene;
  vtkNew<vtkSTLReader> gears;
  gears->SetFileName((data + "/gears.stl").c_str());
  vtkNew<vtkSTLReader> shark;
  shark->SetFileName((data + "/Grey_Nurse_Shark.stl").c_str());
  vtkNew<vtkPLYReader> bunny;
  bunny->SetFileName((data + "/bunny.ply").c_str());
  vtkNew<vtkMultiBlockDataSet> blocks;
  const double centres[3][3] = { { -1.1, 0, 0 }, { 1.0, 0.2, 0 }, { 0, -0.1, 1.0 } };
  blocks->SetBlock(0, Place(gears, 1.6, centres[0]));
  blocks->SetBlock(1, Place(shark, 2.0, centres[1]));
  blocks->SetBlock(2, Place(bunny, 1.2, centres[2]));
  scene.Read = scene.Read && (blocks->GetNumberOfBlocks() == 3);
  vtkNew<vtkDeferredCompatibility::OpenGLCompositePolyDataMapper> mapper;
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

  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->AddActor(models);
  renderer->GetActiveCamera()->Elevation(25);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.2);
  renderer->ResetCameraClippingRange();
  scene.Turning = models;
  const double axis[3] = { 0, 1, 0 };
  std::copy(axis, axis + 3, scene.Axis);
  return scene;
}

/// Caffeine (caffeine.pdb) through vtkMoleculeMapper, ball and stick: its
/// atoms and bonds are sphere and stick imposters.
inline Scene AddCaffeine(vtkRenderer* renderer, const std::string& data)
{
  Scene scene;
  vtkNew<vtkPDBReader> reader;
  reader->SetFileName((data + "/caffeine.pdb").c_str());
  reader->Update();
  scene.Read = scene.Read && reader->GetNumberOfAtoms() > 20;
  vtkNew<vtkMoleculeMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort(1)); // port 1: the molecule
  mapper->UseBallAndStickSettings();
  vtkNew<vtkActor> molecule;
  molecule->SetMapper(mapper);
  molecule->GetProperty()->SetSpecular(0.3);
  molecule->GetProperty()->SetSpecularPower(30);

  renderer->SetBackground(0.32, 0.34, 0.43);
  renderer->AddActor(molecule);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(2.2);
  renderer->ResetCameraClippingRange();
  scene.Turning = molecule;
  const double axis[3] = { 0, 1, 0 };
  std::copy(axis, axis + 3, scene.Axis);
  return scene;
}

}

#endif
