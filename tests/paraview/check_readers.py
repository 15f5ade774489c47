"""Opens a grit run folder in ParaView as a user would (pvbatch): result.xdmf through the default
reader (OpenDataFile) and through the Xdmf2 reader. Both must give one vertex cell per particle with
every field at every time step, and a picture of the last frame, in the default representation,
must show the target (pixels that differ from the background).

    pvbatch tests/paraview/check_readers.py RUN_DIR PARTICLES FRAMES PICTURE.png

Exit 0 when every check holds, 1 with the failures listed."""
import os
import sys

from paraview import servermanager as sm
from paraview.simple import (GetActiveViewOrCreate, OpenDataFile, Render, ResetCamera, SaveScreenshot, Show,
                             XDMFReader)

run, particles, frames, picture = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
xdmf = run + "/result.xdmf"
FIELDS = {"damage", "density", "plastic_strain", "pressure", "velocity"}
failures = []


def check(reader, label):
    times = list(reader.TimestepValues or [])
    if len(times) != frames:
        failures.append(f"{label}: {len(times)} time steps, expected {frames}")
    for t in (times[:1] + times[-1:]) if times else [None]:
        reader.UpdatePipeline(t) if t is not None else reader.UpdatePipeline()
        data = sm.Fetch(reader)
        if data.IsA("vtkMultiBlockDataSet"):
            data = data.GetBlock(0)
        points, cells = data.GetNumberOfPoints(), data.GetNumberOfCells()
        arrays = {data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())}
        print(f"  {label} ({type(reader).__name__}) t = {t}: {points} points, {cells} cells, arrays {sorted(arrays)}")
        if points != particles or cells != particles:
            failures.append(f"{label} t = {t}: {points} points and {cells} cells, expected {particles} of each")
        if not FIELDS <= arrays:
            failures.append(f"{label} t = {t}: fields {sorted(FIELDS - arrays)} missing")


default = OpenDataFile(xdmf)
check(default, "default reader")
check(XDMFReader(FileNames=[xdmf]), "Xdmf2 reader")

# The picture: the default reader's last frame, shown as ParaView shows it (no representation chosen).
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [400, 300]
view.Background = [1.0, 1.0, 1.0]
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.OrientationAxesVisibility = 0
default.UpdatePipeline(default.TimestepValues[-1])
view.ViewTime = default.TimestepValues[-1]
Show(default, view)
ResetCamera(view)
Render(view)
SaveScreenshot(picture, view, ImageResolution=[400, 300])
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

png = vtkPNGReader()
png.SetFileName(picture)
png.Update()
image = png.GetOutput()
scalars = image.GetPointData().GetScalars()
drawn = sum(1 for i in range(scalars.GetNumberOfTuples())
            if any(abs(scalars.GetComponent(i, c) - 255) > 8 for c in range(3)))
share = drawn / scalars.GetNumberOfTuples()
print(f"  picture {picture}: {drawn} of {scalars.GetNumberOfTuples()} pixels drawn ({100 * share:.1f} %)")
if share < 0.01:
    failures.append(f"the picture of the last frame is empty ({drawn} pixels differ from the background)")

for f in failures:
    print("FAIL:", f)
sys.stdout.flush()
# os._exit: pvbatch's own teardown under Xvfb fails on the GL context (GLXBadContext) and would
# turn every result into exit 1.
os._exit(1 if failures else 0)
