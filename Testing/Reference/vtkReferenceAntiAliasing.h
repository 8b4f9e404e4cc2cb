// Ground truth for anti-aliasing: the picture supersampled n x n and box
// filtered, as if rendered n times the size and averaged over each pixel.
// Rendered as n^2 frames of the window's size whose projection is shifted by
// the sub-pixel offsets of an ordered n x n grid (the camera's window
// centre), so that 64x supersampling of a 1280x720 frame needs no 10240x5760
// window. The renderer draws as it is set up (use VTK's forward rendering).
#ifndef vtkReferenceAntiAliasing_h
#define vtkReferenceAntiAliasing_h

#include "vtkReferenceMotionBlur.h" // Capture(), RMSE()

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vtkReferenceAntiAliasing
{
/// The average of n x n renders at the sub-pixel offsets ((i + 0.5) / n -
/// 0.5, (j + 0.5) / n - 0.5), RGB floats in [0, 1].
inline std::vector<float> Supersample(vtkRenderWindow* window, vtkRenderer* renderer, int n)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  double centre[2];
  camera->GetWindowCenter(centre);
  const int* size = renderer->GetSize();
  std::vector<double> sum;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      // The window centre is in normalized device units: 2 / size a pixel.
      camera->SetWindowCenter(centre[0] + 2.0 * ((i + 0.5) / n - 0.5) / size[0],
        centre[1] + 2.0 * ((j + 0.5) / n - 0.5) / size[1]);
      window->Render();
      const std::vector<float> frame = vtkReferenceMotionBlur::Capture(window);
      sum.resize(frame.size(), 0.0);
      for (size_t k = 0; k < frame.size(); ++k)
      {
        sum[k] += frame[k];
      }
    }
  }
  camera->SetWindowCenter(centre[0], centre[1]);
  std::vector<float> average(sum.size());
  for (size_t k = 0; k < sum.size(); ++k)
  {
    average[k] = static_cast<float>(sum[k] / (n * n));
  }
  return average;
}

/// The ghost test's scene: a red ball (radius 0.8, at the origin) over a
/// floor of 0.8-unit tiles in green and blue at z = -1, (2 columns + 1) x
/// (2 rows + 1) of them, on a dark blue background: no red anywhere but the
/// ball (no specular). The camera looks down -z from (0, 0, 12), 30 degrees.
struct RedBallScene
{
  vtkSmartPointer<vtkActor> Ball;
  std::vector<vtkSmartPointer<vtkActor>> Tiles;
};

inline RedBallScene AddRedBallScene(vtkRenderer* renderer, int columns, int rows)
{
  RedBallScene scene;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 12);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  camera->SetClippingRange(1, 100);
  renderer->SetBackground(0.0, 0.1, 0.3);
  for (int i = -columns; i <= columns; ++i)
  {
    for (int j = -rows; j <= rows; ++j)
    {
      vtkNew<vtkPlaneSource> tile;
      tile->SetOrigin(0.8 * i - 0.4, 0.8 * j - 0.4, -1);
      tile->SetPoint1(0.8 * i + 0.4, 0.8 * j - 0.4, -1);
      tile->SetPoint2(0.8 * i - 0.4, 0.8 * j + 0.4, -1);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(tile->GetOutputPort());
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.0, (i + j) % 2 ? 0.8 : 0.3, (i + j) % 2 ? 0.3 : 0.8);
      renderer->AddActor(actor);
      scene.Tiles.push_back(actor);
    }
  }
  vtkNew<vtkSphereSource> source;
  source->SetRadius(0.8);
  source->SetThetaResolution(32);
  source->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  scene.Ball = vtkSmartPointer<vtkActor>::New();
  scene.Ball->SetMapper(mapper);
  scene.Ball->GetProperty()->SetColor(1.0, 0.0, 0.0);
  renderer->AddActor(scene.Ball);
  return scene;
}

/// The ball alone where it is now (the tiles hidden for one render), RGB
/// floats: where a ghost is not looked for.
inline std::vector<float> Footprint(vtkRenderWindow* window, RedBallScene& scene)
{
  for (auto& tile : scene.Tiles)
  {
    tile->VisibilityOff();
  }
  window->Render();
  const std::vector<float> footprint = vtkReferenceMotionBlur::Capture(window);
  for (auto& tile : scene.Tiles)
  {
    tile->VisibilityOn();
  }
  return footprint;
}

/// The largest red (of 255) in `picture` outside the pixels within `margin`
/// of where `footprint` is red: what a moving red ball left behind.
inline int GhostRed(
  const std::vector<float>& picture, const std::vector<float>& footprint, int w, int h, int margin)
{
  int worst = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      bool near = false;
      for (int dj = -margin; dj <= margin && !near; ++dj)
      {
        for (int di = -margin; di <= margin && !near; ++di)
        {
          const int x = std::min(std::max(i + di, 0), w - 1);
          const int y = std::min(std::max(j + dj, 0), h - 1);
          near = footprint[3 * (static_cast<size_t>(y) * w + x)] > 0.f;
        }
      }
      if (!near)
      {
        worst = std::max(worst,
          static_cast<int>(std::lround(255.0 * picture[3 * (static_cast<size_t>(j) * w + i)])));
      }
    }
  }
  return worst;
}
}

#endif
