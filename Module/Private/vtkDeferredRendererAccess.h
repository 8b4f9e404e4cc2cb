// vtkDeferredRendererAccess: two members of vtkRenderer that VTK keeps
// protected, which a render pass that replaces the renderer's own geometry
// pass needs (private, header only):
// - the pick list (vtkPropPicker's PickFromList), which VTK's selection
//   render draws instead of every prop;
// - LastRenderingUsedDepthPeeling, which VTK's renderer sets when it draws
//   translucent geometry (1 when it peeled, 0 when it blended) and
//   applications read back.
// Reached through pointers to the members, named in a class derived from
// vtkRenderer (never made), as C++ allows.
#ifndef vtkDeferredRendererAccess_h
#define vtkDeferredRendererAccess_h

#include "vtkRenderer.h"

class vtkDeferredRendererAccess : public vtkRenderer
{
public:
  static vtkPropCollection* GetPickFromProps(vtkRenderer* renderer)
  {
    vtkPropCollection* vtkRenderer::*list = &vtkDeferredRendererAccess::PickFromProps;
    return renderer->*list;
  }
  static void SetLastRenderingUsedDepthPeeling(vtkRenderer* renderer, bool used)
  {
    vtkTypeBool vtkRenderer::*flag = &vtkDeferredRendererAccess::LastRenderingUsedDepthPeeling;
    renderer->*flag = used ? 1 : 0;
  }

  vtkDeferredRendererAccess() = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkDeferredRendererAccess.h
