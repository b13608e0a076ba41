<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PartAwareOFFReader" class="vtkPartAwareOFFReader" label="PartAware OFF Reader">
      <Documentation short_help="Read an ASCII Object File Format (.off) polygon mesh."
                     long_help="Read an ASCII Object File Format (.off) polygon mesh.">
        The file's vertices become points and its faces polygons, in file order, so line i of a
        Princeton Segmentation Benchmark .seg file labels cell i. A malformed file (wrong counts,
        indices out of range, NaN coordinates) is an error naming the file and line, and the
        output is empty.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .off file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format (PartAware)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
