<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PartAwareDistance" class="vtkPartAwareDistance" label="PartAware Distance">
      <Documentation short_help="Part-aware (and geodesic, angular, VSI, SDF) distance from source faces."
                     long_help="Part-aware (and geodesic, angular, VSI, SDF) distance from source faces.">
        The shortest-path distance over the dual graph (faces as nodes) from the nearest source
        face, under the blended metric of the paper's eq. 3 with its segmentation weights. The
        input is the first output of PartAware Volumetric Shape Image; the output carries the
        cell and point array PartAwareDistance.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh with the VolumetricShapeImage cell array.</Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="SourceFaces" label="Source Faces" command="AddSourceFace"
                            clean_command="RemoveAllSourceFaces" repeat_command="1"
                            number_of_elements_per_command="1" use_index="0"
                            number_of_elements="1" default_values="0">
        <Documentation>Source faces (cell ids); each face's distance is to the nearest source.</Documentation>
      </IdTypeVectorProperty>
      <StringVectorProperty name="DistanceArrayName" label="Distance Array Name"
                            command="SetDistanceArrayName" number_of_elements="1"
                            default_values="PartAwareDistance" panel_visibility="advanced">
        <Documentation>Name of the output distance array (cell and point).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="PartAware"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
