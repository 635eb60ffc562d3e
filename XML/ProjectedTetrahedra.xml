<ServerManagerConfiguration>
  <!--
    Projected Tetrahedra (Shirley & Tuchman 1990) in ParaView.

    How the mode gets into the Volume representation's "Select Mapper"
    (SelectMapper): ParaView's composite representations for unstructured
    and structured grids hold a "VolumeRepresentation" subproxy (a
    vtkUnstructuredGridVolumeRepresentation). Its SI class registers VTK's
    four mappers in C++; the XML has no element for AddVolumeMapper. The
    Extensions below add to the composite representation:
      1. a SubProxy "PTVolumeMapper" (our mapper), whose properties are
         exposed in the panel's existing "Volume Rendering" group (ParaView
         5.11 puts groups of the same label together under one header),
         shown only when Representation is Volume and our mode is selected;
      2. a SubProxy "PTVolumeModeRegistrar" (vtkPTVolumeModeRegistrar, in
         Plugin/ServerManager) that calls
         VolumeRepresentation->AddVolumeMapper(mode, PTVolumeMapper);
      3. a helper <Property> whose PTVolumeModeDomain
         (vtkSMPTVolumeModeDomain) appends the mode to SelectMapper's list
         and gives the registrar the mapper and the representation.
    The mapper and the registrar live on the render and data servers only
    (volumes always render there): a client without the plugin then never
    has to create one of our VTK classes, which ParaView answers with
    abort(). Only the domain runs on the client. No existing proxy,
    subproxy or property is redefined (a redefined property would be
    ignored: the first definition of a name wins).
  -->

  <!-- ==================================================================== -->
  <ProxyGroup name="mappers">
    <Proxy name="PTVolumeMapper"
           class="vtkPTVolumeMapper"
           label="Projected Tetrahedra (Shirley-Tuchman)"
           processes="renderserver|dataserver">
      <Documentation short_help="Projected tetrahedra volume mapper.">
        Direct volume rendering of tetrahedral meshes by cell projection
        (Shirley and Tuchman 1990): cells sorted back to front, each
        tetrahedron classified and split into one to four triangles around
        its thick point, colour and opacity from ray integration, Gouraud
        shaded and composited back to front.
      </Documentation>
      <IntVectorProperty name="Method"
                         label="Method"
                         command="SetMethod"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Classic (1990)" />
          <Entry value="1" text="Exact" />
        </EnumerationDomain>
        <Documentation>
          Rendering method. Classic (1990): the paper, step by step; colour
          and opacity are integrated once per tetrahedron at its thick
          vertex and interpolated across its one to four triangles. Exact:
          every pixel's ray is integrated exactly through every cell
          (piecewise-linear transfer functions in closed form), also with
          the camera inside the mesh and opaque geometry inside cells.
          Python: display.Method = 'Classic (1990)' or 'Exact' (or 0, 1).
        </Documentation>
      </IntVectorProperty>
      <!-- ParaView 5.11's unstructured and structured Volume representations
           have no BlendMode of their own (its image one offers Composite,
           Isosurface and Slice only), so this one, exposed below, is new
           there. Were a representation to define BlendMode itself, the
           exposed property would need override="1" (a second property of
           one name crashes ParaView). Values: vtkVolumeMapper's. -->
      <IntVectorProperty name="BlendMode"
                         label="Blend Mode"
                         command="SetBlendMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Composite" />
          <Entry value="1" text="Maximum Intensity" />
          <Entry value="2" text="Minimum Intensity" />
          <Entry value="3" text="Average Intensity" />
        </EnumerationDomain>
        <Documentation>
          Composite: emission and absorption, composited in visibility
          order. Maximum (Minimum) Intensity: each pixel shows the colour
          and opacity of the largest (smallest) scalar along its ray, as
          VTK's GPU ray cast mapper does for images. Average Intensity: grey,
          the ray's length-weighted mean of opacity times the scalar
          normalized over its range (only scalars in Average IP Scalar
          Range count). The intensity modes are exact for both methods and
          need no visibility order (no sort). Python: display.BlendMode =
          'Maximum Intensity' (or 0 to 3).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AverageIPScalarRange"
                            label="Average IP Scalar Range"
                            command="SetAverageIPScalarRange"
                            number_of_elements="2"
                            default_values="-1e38 1e38">
        <Documentation>
          Average Intensity only: the scalars that are averaged (default:
          all, as vtkVolumeMapper's).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="BlendMode"
                                   value="3" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="IntegrationForm"
                         label="Integration Form"
                         command="SetIntegrationForm"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exponential" />
          <Entry value="1" text="Linear" />
        </EnumerationDomain>
        <Documentation>
          Classic method only (the exact method integrates in closed form).
          Opacity at the thick vertex from its thickness l and the
          extinction tau0, tau1 at its front and back. Exponential:
          alpha = 1 - exp(-l (tau0 + tau1) / 2). Linear:
          alpha = min(1, l (tau0 + tau1) / 2), the paper's cheaper form.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="Method"
                                   value="0" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="OpacityModel"
                         label="Opacity Model"
                         command="SetOpacityModel"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="VTK" />
          <Entry value="1" text="Linear Tau" />
        </EnumerationDomain>
        <Documentation>
          Meaning of the scalar opacity a(s) of the transfer function and
          its Scalar Opacity Unit Distance d, for both methods. VTK:
          extinction tau(s) = -ln(1 - a(s)) / d, as VTK's other volume
          mappers. Linear Tau: tau(s) = a(s) / d, the paper's linear
          particle density.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Ordering"
                         label="Ordering"
                         command="SetOrdering"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Centroid" />
          <Entry value="2" text="MPVO" />
          <Entry value="3" text="Order Independent (A-buffer)" />
        </EnumerationDomain>
        <Documentation>
          Visibility order of the cells. Automatic: MPVO; when the mesh is
          not convex or its order has cycles, MPVO checked per pixel in the
          same pass, and the order-independent A-buffer only for a frame
          where the check finds a fragment out of order. Centroid: centroid distance, fast and
          approximate. MPVO: Williams' meshed-polyhedra visibility order,
          exact for convex acyclic meshes. Order Independent (A-buffer):
          fragments sorted per pixel (needs OpenGL 4.3), right for any mesh.
          "Last Ordering Used" says which one drew the last frame.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ABufferMemoryBudget"
                         label="A-buffer Memory Budget (MiB)"
                         command="SetABufferMemoryBudget"
                         number_of_elements="1"
                         default_values="512">
        <IntRangeDomain name="range" min="1" max="1048576" />
        <Documentation>
          Most GPU memory, in MiB, that the order-independent A-buffer's
          per-pixel fragment lists may take. A frame that needs more is
          drawn again in MPVO order, with a warning ("Last Frame Fell Back").
          Acts where Ordering is Automatic or Order Independent.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="Ordering"
                                   values="0 3" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="CellScalarsToPoints"
                         label="Cell Scalars To Points"
                         command="SetCellScalarsToPoints"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Projected tetrahedra interpolate point scalars. On (the default in
          ParaView, so that colouring by a cell array draws, as with
          ParaView's own modes): a cell array chosen for colouring is first
          averaged to the points. Off: cell arrays are refused with an error
          (the VTK class's default).
        </Documentation>
      </IntVectorProperty>
      <!-- Grid bars (the paper's section 4). No representation of 5.11
           has properties of these names, so no override is needed. -->
      <IntVectorProperty name="GridBars"
                         label="Grid Bars"
                         command="SetGridBars"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="10" />
        <Documentation short_help="Opaque bars along the data's bounding box and N planes per axis.">
          The paper's grid bars (section 4): thin opaque bars along the
          bounding box of the data and along this many evenly spaced planes
          per axis between its faces, on the grid lines of those planes
          (0, the default: none; up to 100 from Python). They are drawn as
          opaque geometry before the volume, so the volume ends at their
          surfaces: a bar in front of a cloud hides it, a bar behind it is
          seen through it, which shows where the volume is transparent.
          In parallel each process draws the box of its own piece.
          Python: display.GridBars = 2.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GridBarsColor"
                            label="Grid Bars Color"
                            command="SetGridBarsColor"
                            number_of_elements="3"
                            default_values="1 1 1"
                            panel_widget="color_selector">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>
          The colour of the grid bars, lit by the view's lights like any
          surface.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="GridBars"
                                   value="0"
                                   inverse="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GridBarsWidth"
                            label="Grid Bars Width"
                            command="SetGridBarsWidth"
                            number_of_elements="1"
                            default_values="0.005">
        <DoubleRangeDomain name="range" min="0" max="0.05" />
        <Documentation>
          The side of a grid bar as a fraction of the diagonal of the data's
          bounding box (default 0.005).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="GridBars"
                                   value="0"
                                   inverse="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="AutoAdjustSampleDistances"
                         label="Auto Adjust Sample Distances"
                         command="SetAutoAdjustSampleDistances"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Frame rates while the camera moves. On (default): during
          ParaView's interactive renders (the view asks for 5 frames a
          second while you rotate) the volume is drawn on a coarser pixel
          grid, Image Sample Distance times coarser, chosen from the last
          frame's time against the time the view allows (as VTK's ray-cast
          mappers do), and scaled up; still renders (when the camera stops)
          are drawn at Minimum Image Sample Distance, 1: the full image.
          Above the view's LOD Threshold (Settings, Render View, 20 MB by
          default) ParaView shows its own stand-in while you rotate instead
          of calling the volume at all: raise the threshold to see the
          reduced volume (README, "Interactive rendering"). Off: every
          render is drawn at Image Sample Distance.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ImageSampleDistance"
                            label="Image Sample Distance"
                            command="SetImageSampleDistance"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="100" />
        <Documentation>
          With Auto Adjust Sample Distances off: viewport pixels per drawn
          pixel along each axis, for every render (1: the full image).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="AutoAdjustSampleDistances"
                                   value="0" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumImageSampleDistance"
                            label="Minimum Image Sample Distance"
                            command="SetMinimumImageSampleDistance"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="100" />
        <Documentation>
          With Auto Adjust Sample Distances on: the finest grid, and the one
          still renders are drawn at (1: the full image).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="AutoAdjustSampleDistances"
                                   value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumImageSampleDistance"
                            label="Maximum Image Sample Distance"
                            command="SetMaximumImageSampleDistance"
                            number_of_elements="1"
                            default_values="10"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="100" />
        <Documentation>
          With Auto Adjust Sample Distances on: the coarsest grid an
          interactive render may use (10: a tenth of the view's width).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="AutoAdjustSampleDistances"
                                   value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="VectorMode"
                         command="SetVectorMode"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="never">
        <Documentation>
          Which scalar of a multi-component array is rendered. 2 (from the
          colour function, fixed in ParaView): what the colour menu picks,
          Magnitude or a component, through the colour map's VectorMode and
          VectorComponent, as ParaView's own volume modes do.
        </Documentation>
      </IntVectorProperty>

      <!-- Read-only: what the last frame did (pulled from the first data
           server process, the one that renders in builtin and client-server
           sessions; under MPI each rank draws its own piece). -->
      <IntVectorProperty name="LastOrderingUsed"
                         label="Last Ordering Used"
                         command="GetLastOrderingUsed"
                         information_only="1"
                         panel_visibility="default">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Centroid" />
          <Entry value="2" text="MPVO" />
          <Entry value="3" text="Order Independent (A-buffer)" />
          <Entry value="4" text="Custom" />
          <Entry value="5" text="None (intensity blend mode)" />
        </EnumerationDomain>
        <Documentation>
          The ordering that drew the last frame (Automatic resolved; MPVO
          also after a fall-back from the A-buffer).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastFrameFellBack"
                         label="Last Frame Fell Back"
                         command="GetLastFrameFellBack"
                         information_only="1"
                         panel_visibility="default">
        <BooleanDomain name="bool" />
        <Documentation>
          On when the last order-independent frame needed more than the
          A-buffer memory budget and was drawn again in MPVO order.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LastOrderVerified"
                         label="Last Order Verified"
                         command="GetLastOrderVerified"
                         information_only="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          On when Automatic drew the last frame of a non-convex (or cyclic)
          mesh in MPVO order and the per-pixel check found every pixel
          composited back to front, so the A-buffer was not needed.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="LastNumberOfOrderViolations"
                            label="Order Violations"
                            command="GetLastNumberOfOrderViolations"
                            information_only="1"
                            panel_visibility="advanced">
        <Documentation>
          Pixels where the last frame's order check found fragments out of
          order by more than 0.5/255 of opacity (the frame was then drawn
          again through the A-buffer); 0 when it passed or did not run.
        </Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfTetrahedra"
                            label="Tetrahedra"
                            command="GetNumberOfTetrahedra"
                            information_only="1"
                            panel_visibility="default">
        <Documentation>Tetrahedra in the last frame's mesh (this process's piece).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="LastNumberOfCellsInCycles"
                            label="Cells In Visibility Cycles"
                            command="GetLastNumberOfCellsInCycles"
                            information_only="1"
                            panel_visibility="advanced">
        <Documentation>
          Cells in visibility cycles found by the last MPVO traversal (no
          cell order is right for them; Automatic then checks the order per
          pixel and uses the A-buffer where the check fails).
        </Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="LastSortTime"
                            label="Sort Time (s)"
                            command="GetLastSortTime"
                            information_only="1"
                            panel_visibility="advanced">
        <Documentation>Wall-clock seconds the last frame spent ordering the cells.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LastDecomposeTime"
                            label="Decompose Time (s)"
                            command="GetLastDecomposeTime"
                            information_only="1"
                            panel_visibility="advanced">
        <Documentation>
          Wall-clock seconds the last frame spent classifying and splitting
          the tetrahedra into triangles.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LastDrawTime"
                            label="Draw Time (s)"
                            command="GetLastDrawTime"
                            information_only="1"
                            panel_visibility="advanced">
        <Documentation>Wall-clock seconds the last frame spent drawing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LastRenderTime"
                            label="Render Time (s)"
                            command="GetLastRenderTime"
                            information_only="1"
                            panel_visibility="advanced">
        <Documentation>Wall-clock seconds of the whole last frame of the mapper.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LastImageSampleDistance"
                            label="Last Image Sample Distance"
                            command="GetLastImageSampleDistance"
                            information_only="1"
                            panel_visibility="advanced">
        <Documentation>
          The image sample distance the last frame was drawn at (1: the full
          image; above 1 after an interactive render).
        </Documentation>
      </DoubleVectorProperty>

      <!-- Shading (vtkPTVolumeMapper::SetShade): ParaView 5.11's
           unstructured and structured Volume representations have no Shade
           of their own, and their Ambient, Diffuse, Specular and Specular
           Power go to the surface's vtkProperty only, so these are new
           there (the names are not the representation's). -->
      <IntVectorProperty name="Shade"
                         label="Shade"
                         command="SetShade"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Light the emission with the view's lights (its light kit, or the
          light it has) from each cell's constant scalar gradient, as
          ParaView's image Volume representation does with Shade on (VTK's
          GPU ray cast lighting model). Exact with the Exact method, once
          per cell with Classic. Composite blend mode only. Python:
          display.Shade = 1.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ShadeAmbient"
                            label="Shade Ambient"
                            command="SetShadeAmbient"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The ambient coefficient of the lighting with Shade on, as vtkVolumeProperty's Ambient.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shade" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShadeDiffuse"
                            label="Shade Diffuse"
                            command="SetShadeDiffuse"
                            number_of_elements="1"
                            default_values="0.7">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The diffuse coefficient of the lighting with Shade on, as vtkVolumeProperty's Diffuse.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shade" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShadeSpecular"
                            label="Shade Specular"
                            command="SetShadeSpecular"
                            number_of_elements="1"
                            default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The specular coefficient of the lighting with Shade on, as vtkVolumeProperty's Specular.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shade" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShadeSpecularPower"
                            label="Shade Specular Power"
                            command="SetShadeSpecularPower"
                            number_of_elements="1"
                            default_values="10.0">
        <DoubleRangeDomain name="range" min="0" max="128" />
        <Documentation>The exponent of the specular highlight with Shade on, as vtkVolumeProperty's Specular Power.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shade" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="ShadeGradient"
                         label="Shade Gradient"
                         command="SetShadeGradient"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cell" />
          <Entry value="1" text="Smoothed" />
        </EnumerationDomain>
        <Documentation>
          The gradient that lights a cell with Shade on. Cell: the
          tetrahedron's constant scalar gradient. Smoothed: per point the
          volume-weighted mean of the gradients of the cells sharing it,
          interpolated inside each cell and taken at the midpoint of each
          pixel's segment through it (still exact with the Exact method;
          Classic lights its vertices with it). Python:
          display.ShadeGradient = 'Smoothed'.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shade" value="1" />
        </Hints>
      </IntVectorProperty>
      <!-- Embedded isosurfaces (vtkPTVolumeMapper::SetEmbeddedIsosurfaces):
           ParaView 5.11's unstructured Volume representation has no
           isosurface values (its image one has, IsosurfaceValues, for its
           Isosurface blend mode), so the values are the mapper's own
           (SetNumberOfIsosurfaces and SetIsosurfaceValue, the commands of
           vtkImageVolumeRepresentation's), with an opacity for all. -->
      <IntVectorProperty name="EmbeddedIsosurfaces"
                         label="Isosurfaces"
                         command="SetEmbeddedIsosurfaces"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Draw the Isosurface Values as surfaces embedded in the volume:
          where a pixel's ray crosses a value, the colour map's colour at
          that value is composited there with the Isosurface Opacity,
          between the volume in front and the volume behind (the paper's
          transparent isosurfaces). Exact with the Exact method, marching
          tetrahedra with Classic. Composite blend mode only. Python:
          display.EmbeddedIsosurfaces = 1.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="IsosurfaceValues"
                            label="Isosurface Values"
                            command="SetIsosurfaceValue"
                            set_number_command="SetNumberOfIsosurfaces"
                            number_of_elements="0"
                            number_of_elements_per_command="1"
                            repeat_command="1"
                            use_index="1">
        <Documentation>
          The scalar values of the embedded isosurfaces, as the image
          Volume representation's Isosurface Values. A value outside the
          data's range draws nothing; NaN is an error. Python:
          display.IsosurfaceValues = [v1, v2].
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="EmbeddedIsosurfaces" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IsosurfaceOpacity"
                            label="Isosurface Opacity"
                            command="SetDefaultIsosurfaceOpacity"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="-1" max="1" />
        <Documentation>
          The opacity of every embedded isosurface, from 0 (not drawn) to
          1 (opaque: the classic isosurface rendering); -1 takes the
          opacity map's value at each isovalue, as VTK's isosurface blend
          does.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="EmbeddedIsosurfaces" value="1" />
        </Hints>
      </DoubleVectorProperty>
    </Proxy>

    <!-- Server side of the mode's registration: see the comment at the top
         and Plugin/ServerManager/vtkPTVolumeModeRegistrar.h. -->
    <Proxy name="PTVolumeModeRegistrar"
           class="vtkPTVolumeModeRegistrar"
           processes="renderserver|dataserver">
      <Documentation short_help="Internal: adds the mode to the Volume representation.">
        Internal to the plugin, never shown in the panel: on the servers it
        adds the Projected Tetrahedra mapper to the Volume representation's
        Select Mapper modes.
      </Documentation>
      <StringVectorProperty name="ModeName"
                            command="SetModeName"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="never">
        <Documentation>
          The name Select Mapper lists for the mode (set by the plugin, not
          shown in the panel).
        </Documentation>
      </StringVectorProperty>
      <ProxyProperty name="Mapper"
                     command="SetMapper"
                     panel_visibility="never">
        <Documentation>
          The mode's vtkPTVolumeMapper (set by the plugin, not shown in the
          panel).
        </Documentation>
      </ProxyProperty>
      <ProxyProperty name="Representation"
                     command="SetRepresentation"
                     panel_visibility="never">
        <Documentation>
          The volume representation the mapper is added to (set by the
          plugin, not shown in the panel).
        </Documentation>
      </ProxyProperty>
    </Proxy>
  </ProxyGroup>

  <!-- ==================================================================== -->
  <ProxyGroup name="sources">
    <SourceProxy name="BinaryStarSource"
                 class="vtkPTBinaryStarSource"
                 label="Binary Star (Shirley-Tuchman)">
      <Documentation short_help="The paper's binary star test scene.">
        A smooth two-lobed density on the paper's 33 x 33 x 15 node grid:
        two Gaussian lobes inside a faint common envelope, point scalars
        "density" in [0, 1]. The output is image data; apply
        "Tetrahedralize (Shirley-Tuchman)" to volume render it with
        projected tetrahedra.
      </Documentation>
      <IntVectorProperty name="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="33 33 15">
        <IntRangeDomain name="range" min="2 2 2" />
        <Documentation>
          Number of grid nodes along x, y and z (the paper's grid: 33 x 33 x
          15 nodes, 71,680 tetrahedra once tetrahedralized).
        </Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <!-- ==================================================================== -->
  <ProxyGroup name="filters">
    <SourceProxy name="PTTetrahedralize"
                 class="vtkPTTetrahedralize"
                 label="Tetrahedralize (Shirley-Tuchman)">
      <Documentation short_help="Split every 3-D cell into tetrahedra, crack free.">
        Structured cells become 5 tetrahedra each, alternating in a 3-D
        checkerboard so that neighbours agree on shared faces (figure 1 of
        the paper); unstructured 3-D cells are split conformingly;
        tetrahedra pass through; 0-, 1- and 2-D cells are dropped.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <Documentation>
          The data set whose 3-D cells are split into tetrahedra: any data
          set (image, rectilinear, structured or unstructured grid).
        </Documentation>
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Alphabetical" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <!-- ==================================================================== -->
  <ProxyGroup name="representations">
    <!-- The same additions for unstructured grids and for structured grids
         (vtkStructuredGridVolumeRepresentation is a
         vtkUnstructuredGridVolumeRepresentation with the same SI class). -->
    <Extension name="UnstructuredGridRepresentation">
        <SubProxy>
          <Proxy name="PTVolumeMapper"
                 proxygroup="mappers"
                 proxyname="PTVolumeMapper" />
          <ExposedProperties>
            <!-- The label of ParaView's own group, so that 5.11's panel
                 shows these under its "Volume Rendering" header, after
                 Select Mapper. -->
            <PropertyGroup label="Volume Rendering">
              <Property name="Method" />
              <Property name="BlendMode" />
              <Property name="AverageIPScalarRange" />
              <Property name="IntegrationForm" />
              <Property name="OpacityModel" />
              <Property name="Ordering" />
              <Property name="ABufferMemoryBudget" />
              <Property name="CellScalarsToPoints" />
              <Property name="GridBars" />
              <Property name="GridBarsColor" />
              <Property name="GridBarsWidth" />
              <Property name="AutoAdjustSampleDistances" />
              <Property name="ImageSampleDistance" />
              <Property name="MinimumImageSampleDistance" />
              <Property name="MaximumImageSampleDistance" />
              <Property name="LastOrderingUsed" />
              <Property name="LastFrameFellBack" />
              <Property name="LastOrderVerified" />
              <Property name="LastNumberOfOrderViolations" />
              <Property name="NumberOfTetrahedra" />
              <Property name="LastNumberOfCellsInCycles" />
              <Property name="LastSortTime" />
              <Property name="LastDecomposeTime" />
              <Property name="LastDrawTime" />
              <Property name="LastRenderTime" />
              <Property name="LastImageSampleDistance" />
              <Hints>
                <PropertyWidgetDecorator type="CompositeDecorator">
                  <Expression type="and">
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="Representation"
                                             value="Volume" />
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="SelectMapper"
                                             value="Projected Tetrahedra (Shirley-Tuchman)" />
                  </Expression>
                </PropertyWidgetDecorator>
              </Hints>
            </PropertyGroup>
            <!-- Shading: a group of its own after ParaView's. -->
            <PropertyGroup label="Volume Lighting">
              <Property name="Shade" />
              <Property name="ShadeAmbient" />
              <Property name="ShadeDiffuse" />
              <Property name="ShadeSpecular" />
              <Property name="ShadeSpecularPower" />
              <Property name="ShadeGradient" />
              <Hints>
                <PropertyWidgetDecorator type="CompositeDecorator">
                  <Expression type="and">
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="Representation"
                                             value="Volume" />
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="SelectMapper"
                                             value="Projected Tetrahedra (Shirley-Tuchman)" />
                  </Expression>
                </PropertyWidgetDecorator>
              </Hints>
            </PropertyGroup>
            <!-- Embedded isosurfaces: a group of their own. -->
            <PropertyGroup label="Volume Isosurfaces">
              <Property name="EmbeddedIsosurfaces" />
              <Property name="IsosurfaceValues" />
              <Property name="IsosurfaceOpacity" />
              <Hints>
                <PropertyWidgetDecorator type="CompositeDecorator">
                  <Expression type="and">
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="Representation"
                                             value="Volume" />
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="SelectMapper"
                                             value="Projected Tetrahedra (Shirley-Tuchman)" />
                  </Expression>
                </PropertyWidgetDecorator>
              </Hints>
            </PropertyGroup>
          </ExposedProperties>
        </SubProxy>
        <SubProxy>
          <Proxy name="PTVolumeModeRegistrar"
                 proxygroup="mappers"
                 proxyname="PTVolumeModeRegistrar" />
        </SubProxy>
        <Property name="PTVolumeMapperRegistration"
                  is_internal="1"
                  panel_visibility="never">
          <PTVolumeModeDomain name="volume_mode"
                              property="SelectMapper"
                              mode="Projected Tetrahedra (Shirley-Tuchman)"
                              registrar="PTVolumeModeRegistrar"
                              mapper="PTVolumeMapper"
                              representation="VolumeRepresentation" />
          <Documentation>
            Lists "Projected Tetrahedra (Shirley-Tuchman)" in Select Mapper
            and connects the mapper to the volume representation. Carries no
            value.
          </Documentation>
        </Property>
    </Extension>
    <Extension name="StructuredGridRepresentation">
        <SubProxy>
          <Proxy name="PTVolumeMapper"
                 proxygroup="mappers"
                 proxyname="PTVolumeMapper" />
          <ExposedProperties>
            <!-- The label of ParaView's own group, so that 5.11's panel
                 shows these under its "Volume Rendering" header, after
                 Select Mapper. -->
            <PropertyGroup label="Volume Rendering">
              <Property name="Method" />
              <Property name="BlendMode" />
              <Property name="AverageIPScalarRange" />
              <Property name="IntegrationForm" />
              <Property name="OpacityModel" />
              <Property name="Ordering" />
              <Property name="ABufferMemoryBudget" />
              <Property name="CellScalarsToPoints" />
              <Property name="GridBars" />
              <Property name="GridBarsColor" />
              <Property name="GridBarsWidth" />
              <Property name="AutoAdjustSampleDistances" />
              <Property name="ImageSampleDistance" />
              <Property name="MinimumImageSampleDistance" />
              <Property name="MaximumImageSampleDistance" />
              <Property name="LastOrderingUsed" />
              <Property name="LastFrameFellBack" />
              <Property name="LastOrderVerified" />
              <Property name="LastNumberOfOrderViolations" />
              <Property name="NumberOfTetrahedra" />
              <Property name="LastNumberOfCellsInCycles" />
              <Property name="LastSortTime" />
              <Property name="LastDecomposeTime" />
              <Property name="LastDrawTime" />
              <Property name="LastRenderTime" />
              <Property name="LastImageSampleDistance" />
              <Hints>
                <PropertyWidgetDecorator type="CompositeDecorator">
                  <Expression type="and">
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="Representation"
                                             value="Volume" />
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="SelectMapper"
                                             value="Projected Tetrahedra (Shirley-Tuchman)" />
                  </Expression>
                </PropertyWidgetDecorator>
              </Hints>
            </PropertyGroup>
            <!-- Shading: a group of its own after ParaView's. -->
            <PropertyGroup label="Volume Lighting">
              <Property name="Shade" />
              <Property name="ShadeAmbient" />
              <Property name="ShadeDiffuse" />
              <Property name="ShadeSpecular" />
              <Property name="ShadeSpecularPower" />
              <Property name="ShadeGradient" />
              <Hints>
                <PropertyWidgetDecorator type="CompositeDecorator">
                  <Expression type="and">
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="Representation"
                                             value="Volume" />
                    <PropertyWidgetDecorator type="GenericDecorator"
                                             mode="visibility"
                                             property="SelectMapper"
                                             value="Projected Tetrahedra (Shirley-Tuchman)" />
                  </Expression>
                </PropertyWidgetDecorator>
              </Hints>
            </PropertyGroup>
          </ExposedProperties>
        </SubProxy>
        <SubProxy>
          <Proxy name="PTVolumeModeRegistrar"
                 proxygroup="mappers"
                 proxyname="PTVolumeModeRegistrar" />
        </SubProxy>
        <Property name="PTVolumeMapperRegistration"
                  is_internal="1"
                  panel_visibility="never">
          <PTVolumeModeDomain name="volume_mode"
                              property="SelectMapper"
                              mode="Projected Tetrahedra (Shirley-Tuchman)"
                              registrar="PTVolumeModeRegistrar"
                              mapper="PTVolumeMapper"
                              representation="VolumeRepresentation" />
          <Documentation>
            Lists "Projected Tetrahedra (Shirley-Tuchman)" in Select Mapper
            and connects the mapper to the volume representation. Carries no
            value.
          </Documentation>
        </Property>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
