"""pvpython: a bad input gives ParaView's error output, not a crash. A child pvpython opens an
OFF file whose face refers to a vertex that does not exist and runs the plugin's whole pipeline
on it: it must end normally, print the reader's VTK error (file, line, index) on ParaView's
error output, and yield empty outputs; the filters downstream report errors, not crashes.
Usage: pvpython TestPVBadInput.py"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

BAD_OFF = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 7\n"

if len(sys.argv) > 2 and sys.argv[1] == "--child":
    pvtest.load_plugin(globals())
    reader, refs, vsi = pvtest.part_aware_pipeline(sys.argv[2], globals())
    segmentation = PartAwareSegmentation(Input=vsi, NumberOfParts=2)  # noqa: F821
    for name, proxy in (("reader", reader), ("segmentation", segmentation)):
        data, _ = pvtest.fetch_cell_array(proxy, "PartId")
        print("%s cells: %d" % (name, data.GetNumberOfCells()))
    print("the pipeline ran to its end")
    sys.exit(0)

checks = pvtest.Checks()
with tempfile.TemporaryDirectory() as tmp:
    bad = os.path.join(tmp, "bad_index.off")
    with open(bad, "w") as f:
        f.write(BAD_OFF)
    child = subprocess.run([os.environ["PARTAWARE_PVPYTHON"], os.path.abspath(__file__),
                            "--child", bad], capture_output=True, text=True, timeout=600)
print("--- child stdout\n" + child.stdout + "--- child stderr\n" + child.stderr + "---")
checks.check(child.returncode == 0, "the child ended normally (exit code %d)" % child.returncode)
checks.check("the pipeline ran to its end" in child.stdout, "the child ran the whole pipeline")
checks.check("reader cells: 0" in child.stdout and "segmentation cells: 0" in child.stdout,
             "the outputs are empty")
error_lines = [line for line in child.stderr.splitlines()
               if "ERR" in line and "vtkPartAwareOFFReader" in line]
checks.check(len(error_lines) > 0, "ParaView's error output names vtkPartAwareOFFReader")
checks.check(any("bad_index.off:8:" in line and "index 7 is out of range" in line
                 for line in error_lines),
             "the error names the file and line and says the index is out of range")
checks.finish()
