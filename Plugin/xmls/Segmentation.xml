<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PartAwareSegmentation" class="vtkPartAwareSegmentation" label="PartAware Segmentation">
      <Documentation short_help="Cut a mesh into parts with the part-aware metric (paper §5.1)."
                     long_help="Cut a mesh into parts with the part-aware metric (paper §5.1).">
        Spectral clustering (Liu and Zhang 2004, as in the paper) or fuzzy clustering with
        minimum-cut boundaries (Katz and Tal 2003) over the distances of the chosen metric. The
        input is the first output of PartAware Volumetric Shape Image; the output is the mesh
        with the cell array PartId (0 to k-1, every part edge-connected), coloured by it.
        Changing only these parameters does not re-run the ray casting upstream.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh with the VolumetricShapeImage cell array (the first output of PartAware Volumetric Shape Image).</Documentation>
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
                         command="SetNumberOfLandmarks" number_of_elements="1" default_values="150">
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
      <IntVectorProperty name="Metric" command="SetMetric" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Segmentation"/>
          <Entry value="1" text="Sampling"/>
          <Entry value="2" text="Retrieval"/>
          <Entry value="3" text="Geodesic"/>
          <Entry value="4" text="Geodesic Angular"/>
          <Entry value="5" text="Shape Diameter"/>
          <Entry value="6" text="Custom"/>
        </EnumerationDomain>
        <Documentation>The metric, as weights (geodesic, angular, VSI, SDF): the paper's
        Segmentation (0.01, 0.195, 0.795, 0), Sampling (0.01, 0, 0.99, 0) and Retrieval
        (0.02, 0, 0.98, 0) blends, the surface-only Geodesic (1, 0, 0, 0), Geodesic Angular
        (0.2, 0.8, 0, 0) and Shape Diameter (0, 0, 0, 1), or Custom: the four Weights.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Weights" command="SetWeights" repeat_command="1"
                            number_of_elements_per_command="4" number_of_elements="0">
        <Documentation>Custom metric: the weights of the geodesic, angular, VSI and SDF terms, each
        in [0, 1], summing to 1 (checked when the filter runs). Setting them selects Custom; they
        are sent only when given, so a preset Metric is never overridden by them.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Metric" value="6"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="VsiWeighting" command="SetVsiWeighting"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clipped"/>
          <Entry value="1" text="Global"/>
          <Entry value="2" text="Median"/>
        </EnumerationDomain>
        <Documentation>The outlier rule of the VSI difference: Clipped clips the squared reach
        differences at the pooled mean + 2 sigma; Global drops those above it (retrieval); Median
        median-filters the reaches first.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VsiCrossSectionPower" command="SetVsiCrossSectionPower"
                            number_of_elements="1" default_values="128" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Which VSI ray pairs count: pair k of two neighbouring faces weighs
        (1 - (d_k . u)^2)^P, u the step between their centroids, so the pairs across the step
        decide; 0 counts every pair alike.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="VolumetricShapeImageArray" label="Volumetric Shape Image Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="0;0;0;1;VolumetricShapeImage" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of VSIs (the VSI term, gamma).</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="ShapeDiameterArray" label="Shape Diameter Array" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values_delimiter=";" default_values="1;0;0;1;ShapeDiameter" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of shape diameters (the SDF term, delta).</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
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
