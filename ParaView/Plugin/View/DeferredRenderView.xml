<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <RenderViewProxy name="DeferredRenderView"
        class="vtkPVDeferredRenderView"
        label="Deferred Render View"
        processes="client|renderserver|dataserver"
        base_proxygroup="views"
        base_proxyname="RenderView">
      <Documentation short_help="A render view with deferred lighting, SSAO, anti-aliasing and motion blur.">
        A render view with vtkDeferred's effects: deferred lighting on each
        rank before compositing; screen-space ambient occlusion, temporal
        anti-aliasing and motion blur once on the composited image (left
        out, with a warning, when volumes or translucent geometry make
        ParaView composite in order on several ranks).
      </Documentation>

      <IntVectorProperty name="DeferredLighting"
          label="Deferred Lighting"
          command="SetDeferredLighting"
          number_of_elements="1"
          default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Light every covered pixel once from the G-buffer (the same picture
          as VTK's forward lighting). Off: VTK's forward lighting, with the
          effects applied over it.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SSAO"
          label="SSAO"
          command="SetSSAO"
          number_of_elements="1"
          default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Screen-space ambient occlusion from the G-buffer.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="EyeDomeLighting"
          label="Eye-Dome Lighting"
          command="SetEyeDomeLighting"
          number_of_elements="1"
          default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Eye-dome lighting after compositing: a depth cue from the
          composited depth alone, for points, lines and surfaces; its
          shading does not change with the clipping range.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Outlines"
          label="Outlines"
          command="SetOutlines"
          number_of_elements="1"
          default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Silhouette and crease lines after compositing, from the composited
          depth and the normals made from it; one pixel wide at any rank count.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SSAORadiusInfo"
          command="GetSSAORadius"
          information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SSAORadius"
          label="SSAO Radius"
          command="SetSSAORadius"
          number_of_elements="1"
          default_values="0.05"
          information_property="SSAORadiusInfo">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>
          Occlusion radius as a fraction of the diagonal of the opaque
          props' bounds. Negative or not finite: refused with a warning.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SSAOIntensityInfo"
          command="GetSSAOIntensity"
          information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SSAOIntensity"
          label="SSAO Intensity"
          command="SetSSAOIntensity"
          number_of_elements="1"
          default_values="1.0"
          information_property="SSAOIntensityInfo">
        <DoubleRangeDomain name="range" min="0.01" max="16" />
        <Documentation>Exponent on the visibility (1: the physical quantity; larger darkens).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MotionBlur"
          label="Motion Blur"
          command="SetMotionBlur"
          number_of_elements="1"
          default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Motion blur from the G-buffer's velocity; runs only on frames with motion.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MotionBlurShutterInfo"
          command="GetMotionBlurShutter"
          information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MotionBlurShutter"
          label="Motion Blur Shutter"
          command="SetMotionBlurShutter"
          number_of_elements="1"
          default_values="0.5"
          information_property="MotionBlurShutterInfo">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Fraction of the frame interval the shutter is open.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MotionBlurSamplesInfo"
          command="GetMotionBlurSamples"
          information_only="1">
        <SimpleIntInformationHelper />
      </IntVectorProperty>
      <IntVectorProperty name="MotionBlurSamples"
          label="Motion Blur Samples"
          command="SetMotionBlurSamples"
          number_of_elements="1"
          default_values="16"
          information_property="MotionBlurSamplesInfo">
        <IntRangeDomain name="range" min="1" max="128" />
        <Documentation>Samples per pixel in moving tiles.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AntiAliasing"
          label="Anti-Aliasing"
          command="SetAntiAliasing"
          number_of_elements="1"
          default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Temporal anti-aliasing of the composited image: a sub-pixel jitter
          of the camera each frame, blended into a history reprojected with
          the camera's motion.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="FrameReport"
          command="GetFrameReportText"
          information_only="1"
          panel_visibility="never">
        <SimpleStringInformationHelper />
        <Documentation>What the pipeline ran and left out in its last frame (root rank).</Documentation>
      </StringVectorProperty>

      <PropertyGroup label="Deferred Rendering">
        <Property name="DeferredLighting" />
        <Property name="SSAO" />
        <Property name="EyeDomeLighting" />
        <Property name="Outlines" />
        <Property name="SSAORadius" />
        <Property name="SSAOIntensity" />
        <Property name="MotionBlur" />
        <Property name="MotionBlurShutter" />
        <Property name="MotionBlurSamples" />
        <Property name="AntiAliasing" />
      </PropertyGroup>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
