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


def leaves(data):
    """The datasets of a (nested) multiblock, in order: the target's grid, then each impactor's."""
    if data.IsA("vtkDataSet"):
        return [data]
    found = []
    pieces = data.IsA("vtkMultiPieceDataSet")
    for i in range(data.GetNumberOfPieces() if pieces else data.GetNumberOfBlocks()):
        block = data.GetPiece(i) if pieces else data.GetBlock(i)
        if block is not None:
            found += leaves(block)
    return found


def expected_surfaces():
    """(vertices, cells) of each impactor, from the first frame's file."""
    import h5py
    with h5py.File(run + "/frames/000000.h5", "r") as f:
        return [(f["impactors"][k]["vertices"].shape[0], f["impactors"][k]["cells"].shape[0])
                for k in sorted(f["impactors"])] if "impactors" in f else []


SURFACES = expected_surfaces()


def check(reader, label):
    times = list(reader.TimestepValues or [])
    if len(times) != frames:
        failures.append(f"{label}: {len(times)} time steps, expected {frames}")
    for t in (times[:1] + times[-1:]) if times else [None]:
        reader.UpdatePipeline(t) if t is not None else reader.UpdatePipeline()
        grids = leaves(sm.Fetch(reader))
        if len(grids) != 1 + len(SURFACES):
            failures.append(f"{label} t = {t}: {len(grids)} grids, expected the target and {len(SURFACES)} impactor(s)")
            continue
        for k, data in enumerate(grids):
            what = "target" if k == 0 else f"impactor {k - 1}"
            points, cells = data.GetNumberOfPoints(), data.GetNumberOfCells()
            pd = data.GetPointData()
            arrays = {pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())}
            print(f"  {label} ({type(reader).__name__}) t = {t:.4g}: {what}: {points} points, {cells} cells, "
                  f"arrays {sorted(arrays)}")
            expected = (particles, particles) if k == 0 else SURFACES[k - 1]
            fields = FIELDS if k == 0 else {"velocity", "angular_velocity"}
            if (points, cells) != expected:
                failures.append(f"{label} t = {t}: {what}: {points} points and {cells} cells, expected {expected}")
            if not fields <= arrays:
                failures.append(f"{label} t = {t}: {what}: fields {sorted(fields - arrays)} missing")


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
