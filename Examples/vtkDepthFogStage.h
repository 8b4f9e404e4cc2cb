/**
 * @class   vtkDepthFogStage
 * @brief   A stage of one's own for vtkDeferredPipeline: depth fog from the G-buffer.
 *
 * Defined outside the module, as an application would, with the module's
 * public headers only. It declares the one G-buffer channel it reads
 * (DEPTH, the linear view depth), and draws
 * `frame = frame * (1 - f) + Color * f`, `f = 1 - exp(-Density * max(z - Start, 0))`,
 * over every pixel the G-buffer covers (the background, view depth 0, keeps
 * its colour). Its shader is kept by the frame for each window and
 * renderer (vtkDeferredFrameContext::ReadyQuad()).
 *
 * @code{.cpp}
 * vtkNew<vtkDepthFogStage> fog;
 * fog->SetDensity(0.5);
 * pipeline->AddStage(fog, vtkDeferredStage::AFTER_LIGHTING);
 * @endcode
 */
#ifndef vtkDepthFogStage_h
#define vtkDepthFogStage_h

#include <vtkDeferredFrameContext.h>
#include <vtkDeferredStage.h>
#include <vtkGBufferChannels.h>
#include <vtkObjectFactory.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>

#include <algorithm>
#include <cmath>

class vtkDepthFogStage : public vtkDeferredStage
{
public:
  static vtkDepthFogStage* New() { VTK_STANDARD_NEW_BODY(vtkDepthFogStage); }
  vtkTypeMacro(vtkDepthFogStage, vtkDeferredStage);

  ///@{
  /// Fog per unit of view depth past Start (at least 0; default 0.2).
  vtkSetClampMacro(Density, double, 0.0, 1e30);
  vtkGetMacro(Density, double);
  /// View depth where the fog begins (default 0).
  vtkSetMacro(Start, double);
  vtkGetMacro(Start, double);
  /// The fog's colour (default white).
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  ///@}

  /// The fog over the frame.
  bool Render(vtkDeferredFrameContext* context) override
  {
    vtkTextureObject* viewDepth = context->GetChannelTexture(vtkGBufferChannels::DEPTH);
    vtkShaderProgram* program = viewDepth ? context->ReadyQuad(FragmentShader()) : nullptr;
    if (!program)
    {
      return false;
    }
    viewDepth->Activate();
    program->SetUniformi("viewDepthTexture", viewDepth->GetTextureUnit());
    program->SetUniformf("density", static_cast<float>(this->Density));
    program->SetUniformf("start", static_cast<float>(this->Start));
    const float color[3] = { static_cast<float>(this->Color[0]), static_cast<float>(this->Color[1]),
      static_cast<float>(this->Color[2]) };
    program->SetUniform3f("fogColor", color);
    // Premultiplied fog over the frame; the frame's alpha is kept.
    context->RenderQuad(vtkDeferredFrameContext::OVER);
    viewDepth->Deactivate();
    return true;
  }

  /// The fog's weight at view depth `z` (what the shader computes).
  double FogAt(double z) const
  {
    return z > 0.0 ? 1.0 - std::exp(-this->Density * std::max(z - this->Start, 0.0)) : 0.0;
  }

protected:
  vtkDepthFogStage()
  {
    this->SetStageName("Depth fog");
    this->ReadChannel(vtkGBufferChannels::DEPTH);
  }

  static const char* FragmentShader()
  {
    return "//VTK::System::Dec\n"
           "//VTK::Output::Dec\n"
           "in vec2 texCoord;\n"
           "uniform sampler2D viewDepthTexture;\n"
           "uniform float density;\n"
           "uniform float start;\n"
           "uniform vec3 fogColor;\n"
           "void main()\n"
           "{\n"
           "  float z = texture(viewDepthTexture, texCoord).r;\n"
           "  float f = z > 0.0 ? 1.0 - exp(-density * max(z - start, 0.0)) : 0.0;\n"
           "  gl_FragData[0] = vec4(fogColor * f, f);\n"
           "}\n";
  }

  double Density = 0.2;
  double Start = 0.0;
  double Color[3] = { 1.0, 1.0, 1.0 };

private:
  vtkDepthFogStage(const vtkDepthFogStage&) = delete;
  void operator=(const vtkDepthFogStage&) = delete;
};


#endif
