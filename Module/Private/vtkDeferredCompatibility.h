// vtkDeferredCompatibility.h: the one place where vtkDeferred tells VTK
// versions apart (9.1 on Debian 12, ParaView 5.11's 9.2, 9.7). Not installed;
// the module's sources and its tests include it, nothing else does. Every
// check is a VTK_VERSION_CHECK against a release: development snapshots
// between two releases take the older side.
#ifndef vtkDeferredCompatibility_h
#define vtkDeferredCompatibility_h

#include "vtkVersionMacros.h"

// The OpenGL loader: GLEW up to 9.3, glad from 9.4.
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#define VTKDEFERRED_VTK_HAS_GLAD 1
#include "vtk_glad.h" // IWYU pragma: export
#else
#define VTKDEFERRED_VTK_HAS_GLAD 0
#include "vtk_glew.h" // IWYU pragma: export
#endif

// The composite mapper. Up to 9.2, vtkCompositePolyDataMapper2 is VTK's
// OpenGL composite mapper (a vtkOpenGLPolyDataMapper itself) and the older
// vtkCompositePolyDataMapper draws each block through a poly-data mapper of
// its own. From 9.3, vtkCompositePolyDataMapper draws through batched
// delegates (vtkOpenGLBatchedPolyDataMapper, each a vtkOpenGLPolyDataMapper),
// and from 9.7 vtkCompositePolyDataMapper2 is gone.
#include "vtkCompositePolyDataMapper.h"
#include "vtkMapper.h"
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
#define VTKDEFERRED_VTK_HAS_BATCHED_COMPOSITE 1
#else
#define VTKDEFERRED_VTK_HAS_BATCHED_COMPOSITE 0
#include "vtkCompositePolyDataMapper2.h"
#endif

namespace vtkDeferredCompatibility
{
#if VTKDEFERRED_VTK_HAS_BATCHED_COMPOSITE
/// VTK's OpenGL composite mapper, the one applications should create.
using OpenGLCompositePolyDataMapper = vtkCompositePolyDataMapper;
#else
using OpenGLCompositePolyDataMapper = vtkCompositePolyDataMapper2;
#endif

/// Whether mapper draws composite data through VTK's OpenGL poly-data
/// mappers with the actor's keys, so that the G-buffer's shader hooks reach
/// each block: vtkCompositePolyDataMapper (per-block mappers up to 9.2,
/// batched delegates from 9.3). vtkCompositePolyDataMapper2 (up to 9.2) is a
/// vtkOpenGLPolyDataMapper and needs no such test.
inline bool DrawsBlocksThroughOpenGLMappers(vtkMapper* mapper)
{
  return mapper && mapper->IsA("vtkCompositePolyDataMapper");
}
}

#endif
// VTK-HeaderTest-Exclude: vtkDeferredCompatibility.h
