<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- The sphere representation: ParaView's SurfaceRepresentation (all its colouring and
         material properties) with vtkParaVizSphereRepresentation's ray-cast sphere mappers.
         ParaVizSpheresExtension.xml.in adds it to every representation that offers Point
         Gaussian (Plugin/CMakeLists.txt writes one Extension per representation). -->
    <RepresentationProxy name="ParaVizSpheresRepresentation"
                         class="vtkParaVizSphereRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation short_help="Every point drawn as a ray-cast sphere with true depth.">
        Draws every point as a sphere ray-cast in the fragment shader: true silhouette, normal
        and depth, so touching spheres intersect as spheres and depth compositing is exact.
        Radius from a point array (SphereRadiusArray) or the constant SphereRadius. Radii that
        are zero, negative or NaN are refused with an error. In the ParaViz Render View spheres
        are clipped to the rank's box when the data carries ghost atoms.
      </Documentation>
      <StringVectorProperty name="SphereRadiusArray"
                            command="SetSphereRadiusArray"
                            number_of_elements="1"
                            default_values="radius">
        <!-- Default: "radius" when the data has it, else None. A represented-array domain never
             falls back to the first array, and its attribute type is one that point data here
             never carries, so the active scalars (the readers' "type") are never taken for
             radii. -->
        <RepresentedArrayListDomain name="array_list"
                                    attribute_type="RationalWeights"
                                    none_string="None (constant radius)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </RepresentedArrayListDomain>
        <Documentation>
          Point array with the radius of each sphere (first component). "radius" by default
          when the data has it (the ParaViz readers always give it), else "None (constant
          radius)", which uses SphereRadius; never the active scalars by default.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="SphereRadius"
                            command="SetSphereRadius"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Radius of every sphere (world units) when no radius array is used.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SphereOcclusionCulling"
                         command="SetSphereOcclusionCulling"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off" />
          <Entry value="1" text="On" />
          <Entry value="2" text="Auto" />
        </EnumerationDomain>
        <Documentation>
          Occlusion culling: each render first draws the spheres that showed last time, reads
          the depth back and draws of the other spheres only those not wholly hidden behind it
          (an exact test on the CPU). The image is the same; in dense systems far fewer spheres
          are shaded. Auto (the default) culls when the OpenGL renderer is a software rasterizer
          (Mesa llvmpipe, softpipe, SWR), where it pays most. Left out for selections,
          translucent spheres, clipping planes and multisampled windows.
        </Documentation>
      </IntVectorProperty>
    </RepresentationProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
