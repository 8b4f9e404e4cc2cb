#include "vtkReferenceAmbientOcclusion.h"
#include "vtkDeferredMotionTracker.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkGBufferPass.h"
#include "vtkImageData.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTriangleFilter.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace
{
// Gather the visible opaque actors' triangles, world coordinates minus the
// camera position.
void CollectTriangles(vtkRenderer* renderer, const double origin[3], std::vector<float>& vertices,
  std::vector<unsigned int>& indices)
{
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    if (!actor->GetVisibility() || !actor->GetMapper() || actor->HasTranslucentPolygonalGeometry())
    {
      continue;
    }
    actor->GetMapper()->Update();
    vtkPolyData* input = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
    if (!input || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
    {
      continue;
    }
    // Polygons as fans from their first point, as VTK's OpenGL mappers draw
    // them: for a warped quad another diagonal would be another surface,
    // and points of the G-buffer would lie under it. Strips go through
    // vtkTriangleFilter.
    vtkNew<vtkPolyData> mesh;
    mesh->SetPoints(input->GetPoints());
    vtkNew<vtkCellArray> fans;
    vtkCellArray* inputPolys = input->GetPolys();
    vtkNew<vtkIdList> polygon;
    for (inputPolys->InitTraversal(); inputPolys->GetNextCell(polygon);)
    {
      for (vtkIdType k = 1; k + 1 < polygon->GetNumberOfIds(); ++k)
      {
        const vtkIdType triangle[3] = { polygon->GetId(0), polygon->GetId(k),
          polygon->GetId(k + 1) };
        fans->InsertNextCell(3, triangle);
      }
    }
    if (input->GetNumberOfStrips() > 0)
    {
      vtkNew<vtkPolyData> strips;
      strips->SetPoints(input->GetPoints());
      strips->SetStrips(input->GetStrips());
      vtkNew<vtkTriangleFilter> triangles;
      triangles->SetInputData(strips);
      triangles->Update();
      vtkCellArray* stripTriangles = triangles->GetOutput()->GetPolys();
      for (stripTriangles->InitTraversal(); stripTriangles->GetNextCell(polygon);)
      {
        fans->InsertNextCell(polygon);
      }
    }
    mesh->SetPolys(fans);
    vtkMatrix4x4* matrix = actor->GetMatrix();
    const unsigned int base = static_cast<unsigned int>(vertices.size() / 3);
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[4] = { 0, 0, 0, 1 };
      mesh->GetPoint(i, p);
      double w[4];
      matrix->MultiplyPoint(p, w);
      for (int k = 0; k < 3; ++k)
      {
        vertices.push_back(static_cast<float>(w[k] / w[3] - origin[k]));
      }
    }
    vtkCellArray* polys = mesh->GetPolys();
    vtkNew<vtkIdList> cell;
    for (polys->InitTraversal(); polys->GetNextCell(cell);)
    {
      if (cell->GetNumberOfIds() == 3)
      {
        for (int k = 0; k < 3; ++k)
        {
          indices.push_back(base + static_cast<unsigned int>(cell->GetId(k)));
        }
      }
    }
  }
}

// Low-discrepancy points in [0,1)^2 (Hammersley), rotated per pixel
// (Cranley-Patterson) so that neighbouring pixels use different rays.
void HammersleyPoint(int i, int n, double& u, double& v)
{
  unsigned int bits = static_cast<unsigned int>(i);
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  u = (i + 0.5) / n;
  v = bits * 2.3283064365386963e-10;
}

double Hash(unsigned int x)
{
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x * 2.3283064365386963e-10;
}
}

namespace vtkReferenceAmbientOcclusion
{
bool Compute(vtkRenderer* renderer, vtkGBufferPass* gbuffer, double radius, int raysPerPixel,
  std::vector<float>& visibility, std::vector<unsigned char>& covered, int threads)
{
  vtkNew<vtkImageData> depth;
  vtkNew<vtkImageData> normals;
  if (!gbuffer->ReadChannel(vtkGBufferPass::DEPTH, depth) ||
    !gbuffer->ReadChannel(vtkGBufferPass::NORMAL, normals))
  {
    return false;
  }
  const int width = gbuffer->GetWidth();
  const int height = gbuffer->GetHeight();
  const size_t count = static_cast<size_t>(width) * height;
  visibility.assign(count, 1.f);
  covered.assign(count, 0);
  vtkDataArray* positions = depth->GetPointData()->GetArray("Position");
  vtkDataArray* windowDepth = depth->GetPointData()->GetArray("WindowDepth");
  vtkDataArray* normalArray = normals->GetPointData()->GetScalars();

  // View-to-world rotation (rows of the view matrix) and the camera origin.
  vtkNew<vtkMatrix4x4> view;
  gbuffer->GetMotionTracker()->GetViewMatrix(view);
  double origin[3];
  renderer->GetActiveCamera()->GetPosition(origin);

  std::vector<float> vertices;
  std::vector<unsigned int> indices;
  CollectTriangles(renderer, origin, vertices, indices);
  if (indices.empty() || !(radius > 0.0))
  {
    for (size_t k = 0; k < count; ++k)
    {
      covered[k] = windowDepth->GetComponent(static_cast<vtkIdType>(k), 0) < 1.0;
    }
    return true;
  }

  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = rtcNewScene(device);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  float* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
    RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size() / 3));
  std::copy(vertices.begin(), vertices.end(), vb);
  unsigned int* ib = static_cast<unsigned int*>(rtcSetNewGeometryBuffer(geometry,
    RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned int), indices.size() / 3));
  std::copy(indices.begin(), indices.end(), ib);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);

  auto work = [&](int first, int step)
  {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t k = first; k < count; k += step)
    {
      const vtkIdType id = static_cast<vtkIdType>(k);
      if (windowDepth->GetComponent(id, 0) >= 1.0)
      {
        continue;
      }
      covered[k] = 1;
      double pv[3];
      double nv[3];
      positions->GetTuple(id, pv);
      normalArray->GetTuple(id, nv);
      double p[3] = { 0, 0, 0 };
      double n[3] = { 0, 0, 0 };
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          // world - origin = R^T * view position (the view translation is
          // -R * origin); normals rotate the same way.
          p[r] += view->GetElement(c, r) * pv[c];
          n[r] += view->GetElement(c, r) * nv[c];
        }
      }
      // Tangent frame around the normal.
      double t[3];
      const double helper[3] = { std::abs(n[0]) < 0.9 ? 1.0 : 0.0, std::abs(n[0]) < 0.9 ? 0.0 : 1.0,
        0.0 };
      t[0] = helper[1] * n[2] - helper[2] * n[1];
      t[1] = helper[2] * n[0] - helper[0] * n[2];
      t[2] = helper[0] * n[1] - helper[1] * n[0];
      const double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
      for (double& x : t)
      {
        x /= tl;
      }
      const double b[3] = { n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
        n[0] * t[1] - n[1] * t[0] };
      // Start just off the surface: float rounding of the position, and the
      // G-buffer's own precision, must not make a ray hit its own triangle.
      const double scale = std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]), radius });
      const double offset = 2e-5 * scale;
      const double rotation[2] = { Hash(static_cast<unsigned int>(2 * k + 1)),
        Hash(static_cast<unsigned int>(2 * k + 2)) };
      int open = 0;
      for (int i = 0; i < raysPerPixel; ++i)
      {
        double u, v;
        HammersleyPoint(i, raysPerPixel, u, v);
        u = std::fmod(u + rotation[0], 1.0);
        v = std::fmod(v + rotation[1], 1.0);
        // Cosine-distributed direction (Malley's method).
        const double rr = std::sqrt(u);
        const double phi = 2.0 * 3.14159265358979 * v;
        const double x = rr * std::cos(phi);
        const double y = rr * std::sin(phi);
        const double z = std::sqrt(std::max(0.0, 1.0 - u));
        RTCRay ray;
        ray.org_x = static_cast<float>(p[0] + n[0] * offset);
        ray.org_y = static_cast<float>(p[1] + n[1] * offset);
        ray.org_z = static_cast<float>(p[2] + n[2] * offset);
        ray.dir_x = static_cast<float>(x * t[0] + y * b[0] + z * n[0]);
        ray.dir_y = static_cast<float>(x * t[1] + y * b[1] + z * n[1]);
        ray.dir_z = static_cast<float>(x * t[2] + y * b[2] + z * n[2]);
        ray.tnear = 0.f;
        ray.tfar = static_cast<float>(radius);
        ray.mask = 0xFFFFFFFF;
        ray.flags = 0;
        ray.time = 0.f;
        rtcOccluded1(scene, &context, &ray);
        open += (ray.tfar >= 0.f) ? 1 : 0; // tfar = -inf when blocked
      }
      visibility[k] = static_cast<float>(open) / raysPerPixel;
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(threads, 1); ++i)
  {
    pool.emplace_back(work, i, std::max(threads, 1));
  }
  for (auto& thread : pool)
  {
    thread.join();
  }
  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return true;
}

void Compare(const std::vector<float>& a, const std::vector<float>& b,
  const std::vector<unsigned char>& covered, double& rmse, double& mae)
{
  double squares = 0.0;
  double absolute = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < covered.size(); ++k)
  {
    if (covered[k])
    {
      const double d = double(a[k]) - double(b[k]);
      squares += d * d;
      absolute += std::abs(d);
      ++n;
    }
  }
  rmse = n ? std::sqrt(squares / n) : 0.0;
  mae = n ? absolute / n : 0.0;
}
}
