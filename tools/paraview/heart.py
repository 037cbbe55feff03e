"""Opens a poroheart run in ParaView with the views a cardiac modeller looks at first: the tissue
warped by its displacement, cut open along y = centre and coloured by the pore (or mixed)
pressure, the fibers as line glyphs on the reference geometry, and the active tension (the
potential too, for a run with electrophysiology); seen from the side, the long axis up. Works on any run directory: arrays are found by name, without their units.

  pvbatch  tools/paraview/heart.py RUN_DIR --screenshots OUT_DIR [--time T] [--size W H]
  pvpython tools/paraview/heart.py RUN_DIR --interact
  POROHEART_RUN=RUN_DIR paraview --script=tools/paraview/heart.py          (the GUI)

Run it with ParaView's own Python (Debian: python3-paraview, which conflicts with python3-vtk9 and
libvtk9-dev, the project's build dependencies: see docs/paraview.md).
"""
import glob
import os
import sys

from paraview.simple import (AssignViewToLayout, CellCenters, Clip, ColorBy, CreateLayout, CreateView, GetAnimationScene,
                             GetColorTransferFunction, Glyph, Interact, PVDReader, Render, SaveScreenshot, Show,
                             WarpByVector)


def arguments(argv):
    run = os.environ.get("POROHEART_RUN", "")
    options = {"screenshots": None, "time": None, "size": (900, 700), "interact": False}
    rest = list(argv)
    while rest:
        a = rest.pop(0)
        if a == "--screenshots":
            options["screenshots"] = rest.pop(0)
        elif a == "--time":
            options["time"] = float(rest.pop(0))
        elif a == "--size":
            options["size"] = (int(rest.pop(0)), int(rest.pop(0)))
        elif a == "--interact":
            options["interact"] = True
        elif a:
            run = a
    pvd = sorted(glob.glob(os.path.join(run, "*.pvd")))
    if not run or not pvd:
        sys.exit(f"heart.py: no .pvd in '{run}': give a poroheart run directory (or set POROHEART_RUN)")
    return pvd[0], options


def array(source, association, stem):
    """The full name of the array whose name without its unit is `stem` (None if absent)."""
    info = source.PointData if association == "POINTS" else source.CellData
    for name in info.keys():
        if name.split(" [")[0] == stem:
            return name
    return None


def coloured(view, source, association, name, title):
    display = Show(source, view)
    ColorBy(display, (association, name))
    display.RescaleTransferFunctionToDataRange(True, False)
    display.SetScalarBarVisibility(view, True)
    GetColorTransferFunction(name).ApplyPreset("Viridis (matplotlib)" if "tension" in title else "Cool to Warm", True)
    view.OrientationAxesVisibility = 1
    return display


def main(argv):
    pvd, options = arguments(argv)
    reader = PVDReader(FileName=pvd)
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) or [0.0]
    t = options["time"] if options["time"] is not None else times[-1]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = t
    reader.UpdatePipeline(t)

    displacement = array(reader, "POINTS", "displacement")
    pressure = array(reader, "POINTS", "pressure")
    fiber = array(reader, "CELLS", "fiber")
    tension = array(reader, "CELLS", "active_tension")
    potential = array(reader, "POINTS", "potential")

    layout = CreateLayout("poroheart")
    views = []

    def new_view(title):
        view = CreateView("RenderView")
        view.ViewTime = t
        view.ViewSize = list(options["size"])
        AssignViewToLayout(view=view, layout=layout, hint=0)
        views.append((title, view))
        return view

    deformed = reader
    if displacement:
        deformed = WarpByVector(Input=reader)
        deformed.Vectors = ["POINTS", displacement]
        deformed.ScaleFactor = 1.0
    # The fields inside the wall: the half behind the plane y = (its centre), seen from -y.
    bounds = reader.GetDataInformation().GetBounds()
    cut = Clip(Input=deformed)
    cut.ClipType = "Plane"
    cut.ClipType.Origin = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])]
    cut.ClipType.Normal = [0.0, 1.0, 0.0]
    cut.Invert = 0
    if pressure:
        coloured(new_view("pressure"), cut, "POINTS", pressure, "pressure")
    elif displacement:
        coloured(new_view("displacement"), cut, "POINTS", displacement, "displacement")
    if fiber:
        view = new_view("fibers")
        surface = Show(reader, view)
        surface.Opacity = 0.15
        centers = CellCenters(Input=reader)
        glyphs = Glyph(Input=centers, GlyphType="Line")
        glyphs.OrientationArray = ["POINTS", fiber]
        glyphs.ScaleArray = ["POINTS", "No scale array"]
        glyphs.GlyphMode = "Uniform Spatial Distribution (Bounds Based)"
        glyphs.MaximumNumberOfSamplePoints = 4000
        glyphs.ScaleFactor = 0.04 * max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
        lines = Show(glyphs, view)
        lines.LineWidth = 2.0
        ColorBy(lines, ("POINTS", fiber, "Z"))
    if tension:
        coloured(new_view("active_tension"), cut, "CELLS", tension, "tension")
    if potential:
        coloured(new_view("potential"), cut, "POINTS", potential, "potential")
    if not views:
        sys.exit(f"heart.py: {pvd} has none of displacement, pressure, fiber, active_tension, potential")

    # From the side, the long axis (z, base up) vertical: the view of the heart papers.
    for _, view in views:
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraPosition = [0.0, -1.0, 0.0]
        view.CameraViewUp = [0.0, 0.0, 1.0]
        view.ResetCamera()
        Render(view)
    if options["screenshots"]:
        os.makedirs(options["screenshots"], exist_ok=True)
        for title, view in views:
            file = os.path.join(options["screenshots"], f"{title}_t{t:.3f}.png")
            SaveScreenshot(file, view, ImageResolution=list(options["size"]))
            print(f"heart.py: {file}")
    if options["interact"]:
        Interact(views[0][1])


if __name__ == "__main__":
    main(sys.argv[1:])
