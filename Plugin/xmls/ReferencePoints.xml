<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PartAwareReferencePoints" class="vtkPartAwareReferencePoints"
                 label="PartAware Reference Points">
      <Documentation short_help="Shape diameter (SDF) and inner reference points of every face (paper §4.2)."
                     long_help="Shape diameter (SDF) and inner reference points of every face (paper §4.2).">
        A cone of rays from each face centroid into the shape gives the shape diameter d_i; the
        reference point r_i = c_i - d_i/2 n_i, the centre of the inscribed sphere touching the
        face, lies near the medial sheet and is then smoothed over neighbouring faces. Output 0
        is the mesh with the cell arrays ShapeDiameter and ReferencePoint; output 1 holds the
        reference points as vertices. The input needs outward, consistently oriented normals.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed triangle mesh (other polygons are triangulated).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfRays" label="Number Of Rays" command="SetNumberOfRays"
                         number_of_elements="1" default_values="31">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Rays per face: fewer is faster, more is less noisy.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" label="Smoothing Iterations"
                         command="SetSmoothingIterations" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Laplacian smoothing passes of the reference points; more for noisy meshes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RayCastingBackend" label="Ray Casting Backend"
                         command="SetRayCastingBackend" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Embree"/>
          <Entry value="1" text="VTK Locator"/>
        </EnumerationDomain>
        <Documentation>Embree (fast; falls back to the VTK locator with a warning when PartAware
        was built without it) or vtkStaticCellLocator.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
                         command="SetNumberOfThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Cap on the cores used (0 = all); results never depend on it.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Reference Points" index="1"/>
      <Hints>
        <ShowInMenu category="PartAware"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
