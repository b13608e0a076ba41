<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PartAwareSampleTessellation" class="vtkPartAwareSampleTessellation" label="PartAware Sample Tessellation">
      <Documentation short_help="Triangle mesh over the samples of vtkPartAwareSampling: the dual of their regions."
                     long_help="Triangle mesh over the samples of vtkPartAwareSampling: the dual of their regions.">
        A triangle joins three samples whose metric Voronoi regions meet at a mesh vertex, so
        the output is a coarse remesh of the input with the samples as its vertices (point
        array FaceId: each sample's face). The input is the first output of PartAware
        Sampling.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The first output of PartAware Sampling (cell arrays PartAwareSample and PartAwareSampleRegion).</Documentation>
      </InputProperty>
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
