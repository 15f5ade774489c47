"""Pictures of a grit run with ParaView, without arguments beyond the run folder:

    xvfb-run -a pvbatch scripts/render.py RUN_DIR [--out DIR] [--size 1280 720] [--no-animation]

Writes into DIR (default RUN_DIR/pictures):
  last.png         the last frame: the target coloured by plastic strain, failed particles (damage 1)
                   marked black, the impactors drawn as grey surfaces;
  crater.png       the same, closed up on the crater (the particles that flowed plastically);
  frames/NNNNNN.png  every frame, as last.png, and animation.mp4 from them where ffmpeg exists.
A field the run did not write is said and left out (the target is then coloured by speed).
Reads result.xdmf through ParaView's Xdmf2 reader, which names the grids ("target", "impactor K: NAME").
"""
import argparse
import os
import shutil
import subprocess
import sys

from paraview import servermanager as sm
from paraview.simple import (ColorBy, CreateView, ExtractBlock, GetColorTransferFunction, GetScalarBar, MergeBlocks,
                             Render, SaveScreenshot, Show, Text, Threshold, XDMFReader)
from vtkmodules.numpy_interface import dataset_adapter as dsa

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("run", help="a grit run folder (holds result.xdmf)")
parser.add_argument("--out", help="folder for the pictures (default RUN/pictures)")
parser.add_argument("--size", type=int, nargs=2, default=[1280, 720], metavar=("W", "H"))
parser.add_argument("--no-animation", action="store_true", help="only last.png and crater.png")
args = parser.parse_args()

xdmf = os.path.join(args.run, "result.xdmf")
if not os.path.isfile(xdmf):
    sys.exit(f"render: {xdmf} not found: give a grit run folder")
out = args.out or os.path.join(args.run, "pictures")
os.makedirs(out, exist_ok=True)

import xml.etree.ElementTree as ElementTree  # noqa: E402

collections = [g.get("Name") for g in ElementTree.parse(xdmf).getroot().find("Domain").findall("Grid")]
if "target" not in collections:
    sys.exit(f"render: {xdmf} has no grid named target (grids: {collections})")
impactor_grids = [name for name in collections if name.startswith("impactor_")]
reader = XDMFReader(FileNames=[xdmf])
target = MergeBlocks(Input=ExtractBlock(Input=reader, Selectors=["//target"]))
impactors = (MergeBlocks(Input=ExtractBlock(Input=reader, Selectors=["//" + name for name in impactor_grids]))
             if impactor_grids else None)
times = list(reader.TimestepValues or [0.0])
target.UpdatePipeline(times[-1])
arrays = set(target.PointData.keys())
colour = "plastic_strain" if "plastic_strain" in arrays else "velocity"
if colour != "plastic_strain":
    print("render: the run wrote no plastic_strain (output.fields); the target is coloured by speed")
if "damage" not in arrays:
    print("render: the run wrote no damage (output.fields); failed particles are not marked")
if not impactor_grids:
    print("render: result.xdmf holds no impactor (a run of an older grit)")

target.UpdatePipeline(times[-1])
first = dsa.WrapDataObject(sm.Fetch(target))
bounds = sm.Fetch(target).GetBounds()
dimension = 2 if bounds[4] == bounds[5] else 3
extent = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
# The particle spacing from the count and the extent (points drawn at about one spacing).
count = max(first.GetNumberOfPoints(), 1)
volume = (bounds[1] - bounds[0]) * (bounds[3] - bounds[2]) * (1.0 if dimension == 2 else bounds[5] - bounds[4])
spacing = (volume / count) ** (1.0 / dimension) if volume > 0 else extent / 100.0

view = CreateView("RenderView")
view.ViewSize = list(args.size)
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]

shown = Show(target, view)
shown.SetRepresentationType("Points")
shown.RenderPointsAsSpheres = 1
ColorBy(shown, ("POINTS", colour, "Magnitude") if colour == "velocity" else ("POINTS", colour))
lut = GetColorTransferFunction(colour)
lut.ApplyPreset("Viridis (matplotlib)", True)
# One colour scale for every picture: 0 to the 98th percentile of the last frame's nonzero values (a few
# particles of the chip reach several times what the crater holds).
import numpy as np  # noqa: E402

last = np.asarray(first.PointData[colour])
last = np.linalg.norm(last, axis=1) if last.ndim == 2 else last
largest = float(np.percentile(last[last > 0], 98)) if (last > 0).any() else 1.0
lut.RescaleTransferFunction(0.0, largest)
lut.AutomaticRescaleRangeMode = "Never"
shown.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "plastic strain" if colour == "plastic_strain" else "speed (m/s)"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
clock = Text()
clock_shown = Show(clock, view)
clock_shown.Color = [0.0, 0.0, 0.0]
clock_shown.WindowLocation = "Upper Left Corner"
clock_shown.FontSize = 14
if "damage" in arrays:
    failed = Threshold(Input=target, Scalars=["POINTS", "damage"])
    if hasattr(failed, "LowerThreshold"):
        failed.LowerThreshold, failed.UpperThreshold = 1.0, 1.0e9
    else:
        failed.ThresholdRange = [1.0, 1.0e9]
    marks = Show(failed, view)
    marks.SetRepresentationType("Points")
    marks.RenderPointsAsSpheres = 1
    marks.ColorArrayName = ["POINTS", ""]
    marks.AmbientColor = marks.DiffuseColor = [0.0, 0.0, 0.0]
if impactors is not None:
    body = Show(impactors, view)
    body.SetRepresentationType("Surface")
    body.ColorArrayName = ["POINTS", ""]
    body.AmbientColor = body.DiffuseColor = [0.55, 0.57, 0.6]


def point_size(zoom):
    """Points about one particle spacing across on the screen."""
    pixels = args.size[1] * spacing / (zoom * (1.0 if dimension == 2 else 1.4))
    return max(2.0, min(pixels, 12.0))


def frame_camera(lo, hi):
    """Fits the camera to the box [lo, hi] (2D: looking down z; 3D: obliquely from above)."""
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    half = max(hi[0] - lo[0], (hi[1] - lo[1]) * args.size[0] / args.size[1]) / 2
    half = max(half, hi[2] - lo[2]) if dimension == 3 else half
    view.CameraParallelProjection = 1 if dimension == 2 else 0
    view.CameraFocalPoint = centre
    if dimension == 2:
        view.CameraPosition = [centre[0], centre[1], centre[2] + 10 * half]
        view.CameraViewUp = [0, 1, 0]
        view.CameraParallelScale = 1.1 * half * args.size[1] / args.size[0]
        return view.CameraParallelScale
    view.CameraPosition = [centre[0] + 1.6 * half, centre[1] + 2.2 * half, centre[2] + 3.2 * half]
    view.CameraViewUp = [0, 1, 0]
    view.CameraViewAngle = 30
    return half


def show_time(t, zoom):
    view.ViewTime = t
    clock.Text = f"t = {t * 1e6:.2f} us" + ("   black: failed (damage 1)" if "damage" in arrays else "")
    shown.PointSize = point_size(zoom)
    if "damage" in arrays:
        marks.PointSize = 1.5 * point_size(zoom)
    Render(view)


def whole_scene_box(t):
    """The target's box at t with the impactors' (they may fly off: clipped at 1.5 target widths)."""
    target.UpdatePipeline(t)
    b = list(sm.Fetch(target).GetBounds())
    if impactors is not None:
        impactors.UpdatePipeline(t)
        ib = sm.Fetch(impactors).GetBounds()
        width = b[1] - b[0]
        for k in range(0, 6, 2):
            if ib[k] <= ib[k + 1]:
                b[k] = max(min(b[k], ib[k]), b[k] - 0.5 * width)
                b[k + 1] = min(max(b[k + 1], ib[k + 1]), b[k + 1] + 0.5 * width)
    return b[0::2], b[1::2]


def crater_box(t):
    """The particles that flowed plastically (or moved) at t, with a margin; the whole target if none."""
    target.UpdatePipeline(t)
    data = dsa.WrapDataObject(sm.Fetch(target))
    x = data.Points
    if colour == "plastic_strain":
        flowed = data.PointData["plastic_strain"] > 0.02
    else:
        flowed = np.linalg.norm(data.PointData["velocity"], axis=1) > 1.0
    if not flowed.any():
        return whole_scene_box(t)
    lo, hi = x[flowed].min(axis=0), x[flowed].max(axis=0)
    margin = 0.25 * max(hi[0] - lo[0], hi[1] - lo[1]) + 3 * spacing
    return [v - margin for v in lo], [v + margin for v in hi]


lo, hi = whole_scene_box(times[-1])
show_time(times[-1], frame_camera(lo, hi))
SaveScreenshot(os.path.join(out, "last.png"), view, ImageResolution=list(args.size))
lo, hi = crater_box(times[-1])
show_time(times[-1], frame_camera(lo, hi))
SaveScreenshot(os.path.join(out, "crater.png"), view, ImageResolution=list(args.size))
written = ["last.png", "crater.png"]

if not args.no_animation:
    frames = os.path.join(out, "frames")
    os.makedirs(frames, exist_ok=True)
    lo, hi = whole_scene_box(times[-1])
    zoom = frame_camera(lo, hi)
    for i, t in enumerate(times):
        show_time(t, zoom)
        SaveScreenshot(os.path.join(frames, f"{i:06d}.png"), view, ImageResolution=list(args.size))
    written.append(f"frames/ ({len(times)} PNG)")
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg:
        rate = max(2, min(25, len(times) // 4))
        subprocess.run([ffmpeg, "-y", "-loglevel", "error", "-framerate", str(rate), "-i",
                        os.path.join(frames, "%06d.png"), "-pix_fmt", "yuv420p", "-vf",
                        "pad=ceil(iw/2)*2:ceil(ih/2)*2", os.path.join(out, "animation.mp4")], check=True)
        written.append("animation.mp4")
    else:
        print("render: no ffmpeg (Debian: apt-get install ffmpeg): the animation is the PNG series only")

print(f"render: {out}: " + ", ".join(written))
sys.stdout.flush()
os._exit(0)  # pvbatch's own teardown under Xvfb fails on the GL context (GLXBadContext)
