<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PartAwareSegmentation" class="vtkPartAwareSegmentation"
                 label="PartAware Segmentation">
      <Documentation short_help="Cut a mesh into parts with the part-aware metric (paper §5.1)."
                     long_help="Cut a mesh into parts with the part-aware metric (paper §5.1).">
        Spectral clustering (Liu and Zhang 2004, as in the paper) or fuzzy clustering with
        minimum-cut boundaries (Katz and Tal 2003) over the distances of the part-aware metric.
        The input is the first output of PartAware Volumetric Shape Image; the output is the mesh
        with the cell array PartId (0 to k-1), every part edge-connected. Changing only these
        parameters does not re-run the ray casting upstream.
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
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Spectral"/>
          <Entry value="1" text="Fuzzy"/>
        </EnumerationDomain>
        <Documentation>Spectral clustering (the paper's) or fuzzy clustering with minimum-cut
        boundaries.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfParts" label="Number Of Parts" command="SetNumberOfParts"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>The number of parts k; 0 picks it automatically, up to Max Parts.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxParts" label="Max Parts" command="SetMaxParts"
                         number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="2" max="256"/>
        <Documentation>Upper bound of the automatic number of parts.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfLandmarks" label="Number Of Landmarks"
                         command="SetNumberOfLandmarks" number_of_elements="1" default_values="200">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Landmark faces of the Nystrom approximation: more is closer to the exact
        spectral embedding and costs memory (landmarks x faces).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FuzzyEpsilon" label="Fuzzy Epsilon" command="SetFuzzyEpsilon"
                            number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>Fuzzy method: a face is crisp when p1 / (p1 + p2) exceeds 0.5 + epsilon;
        larger values widen the fuzzy region that the minimum cut decides.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="SegmentArrayName" label="Segment Array Name"
                            command="SetSegmentArrayName" number_of_elements="1"
                            default_values="PartId" panel_visibility="advanced">
        <Documentation>Name of the output part-id cell array.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
                         command="SetNumberOfThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Cap on the cores used (0 = all); results never depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="PartAware"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
