<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PartAwareVolumetricShapeImage" class="vtkPartAwareVolumetricShapeImage"
                 label="PartAware Volumetric Shape Image">
      <Documentation short_help="Volumetric shape images (VSIs) seen from each face's reference point (paper §4.3)."
                     long_help="Volumetric shape images (VSIs) seen from each face's reference point (paper §4.3).">
        From every face's reference point (the cell array ReferencePoint of PartAware Reference
        Points) rays are cast in fixed directions that come in antipodal pairs; the VSI of a face
        is the chord length along each pair, stored in the cell array VolumetricShapeImage, which
        PartAware Distance and PartAware Segmentation read. Output 1 holds the rays of the probe
        face, for pictures like the paper's Fig. 5.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="reference_points" attribute_type="cell" number_of_components="3"/>
        <Documentation>The first output of PartAware Reference Points.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfDirections" label="Number Of Directions"
                         command="SetNumberOfDirections" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="2" max="2000"/>
        <Documentation>Ray directions m (even; the paper's 100).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SubsetCellSize" label="Subset Cell Size"
                            command="SetSubsetCellSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>For large meshes: ray-cast one reference point per grid cell of this size
        (fraction of the bounding-box diagonal) and interpolate the rest; 0 ray-casts every face.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RayCastingBackend" label="Ray Casting Backend"
                         command="SetRayCastingBackend" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Embree"/>
          <Entry value="1" text="VTK Locator"/>
        </EnumerationDomain>
        <Documentation>Embree (fast) or vtkStaticCellLocator.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="ProbeFace" label="Probe Face" command="SetProbeFace"
                            number_of_elements="1" default_values="-1">
        <Documentation>The face whose VSI rays go to output 1; -1 for none.</Documentation>
      </IdTypeVectorProperty>
      <StringVectorProperty name="ReferencePointArray" label="Reference Point Array"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" default_values_delimiter=";" default_values="0;0;0;1;ReferencePoint"
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" input_domain_name="reference_points">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of reference points (3 components) the rays start from.</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
                         command="SetNumberOfThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Cap on the cores used (0 = all); results never depend on it.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Probe Rays" index="1"/>
      <Hints>
        <ShowInMenu category="PartAware"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
