#include "vtkDeferredAmbientOcclusion.h"

#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "vtkSSAOSampleFS.h"

//------------------------------------------------------------------------------
std::string vtkDeferredAmbientOcclusion::GetShaderCode()
{
  return vtkSSAOSampleFS;
}

//------------------------------------------------------------------------------
void vtkDeferredAmbientOcclusion::Bind(vtkShaderProgram* program) const
{
  if (!program)
  {
    return;
  }
  if (!this->Texture)
  {
    program->SetUniformf("aoIntensity", 0.f); // visibility^0: no darkening
    return;
  }
  this->Texture->Activate();
  program->SetUniformi("aoTexture", this->Texture->GetTextureUnit());
  program->SetUniform2f("aoScale", this->Scale);
  program->SetUniformf("aoIntensity", this->Intensity);
}

//------------------------------------------------------------------------------
void vtkDeferredAmbientOcclusion::Unbind() const
{
  if (this->Texture)
  {
    this->Texture->Deactivate();
  }
}
