#!/usr/bin/env pvpython
"""Render a stemcut run as ParaView shows it: one PNG per snapshot.

Usage (headless):  xvfb-run -a pvpython scripts/paraview_view.py RUN_DIR [--out DIR] [--check]

Opens RUN_DIR/run.xdmf with ParaView's XDMF reader (the one that keeps the collections' names), draws the spheres (point Gaussians scaled
by their radius, coloured by tag: 0 xylem, 1 phloem, 2 pith), every bond as a line coloured by
its break time (-1 while intact: grey), and the cutter and the bench's parts as surfaces, and
writes DIR/snapshot_NNN.png (DIR defaults to RUN_DIR/paraview). --check also asserts that the
reader sees every array docs/output.md lists for run.xdmf and prints them.
"""
import argparse
import os
import sys

import xml.etree.ElementTree as ET

from paraview.simple import (ColorBy, CreateView, ExtractBlock, GetColorTransferFunction, GetScalarBar, Render,
                             SaveScreenshot, Show, XDMFReader)

# docs/output.md, run.xdmf: the particles' and the bonds' attributes
EXPECTED_POINT_ARRAYS = {"radius", "tag", "velocity"}
EXPECTED_CELL_ARRAYS = {"sigma", "broken", "break_time"}


def block(reader, name):
    return ExtractBlock(Input=reader, Selectors=["/Root/" + name])


def collections(xdmf):
    """The names of run.xdmf's temporal collections (particles, bonds, all_bonds, cutter, parts)."""
    domain = ET.parse(xdmf).getroot().find("Domain")
    return [g.get("Name") for g in domain.findall("Grid")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--out", default=None)
    ap.add_argument("--check", action="store_true", help="assert the arrays docs/output.md lists")
    a = ap.parse_args()
    xdmf = os.path.join(a.run_dir, "run.xdmf")
    if not os.path.isfile(xdmf):
        sys.exit(f"paraview_view.py: {xdmf}: no such file (a run folder holds run.xdmf and run.h5)")
    out = a.out or os.path.join(a.run_dir, "paraview")
    os.makedirs(out, exist_ok=True)

    names = collections(xdmf)
    for need in ("particles", "all_bonds"):
        if need not in names:
            sys.exit(f"paraview_view.py: {xdmf}: no collection '{need}' (found {names})")
    reader = XDMFReader(registrationName="run", FileNames=[xdmf])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) or [0.0]
    reader.UpdatePipeline(times[-1])
    points = {reader.PointData[k].GetName() for k in range(len(reader.PointData))}
    cells = {reader.CellData[k].GetName() for k in range(len(reader.CellData))}
    print(f"{xdmf}: {len(times)} snapshots; point arrays {sorted(points)}; cell arrays {sorted(cells)}")
    if a.check:
        missing = (EXPECTED_POINT_ARRAYS - points) | (EXPECTED_CELL_ARRAYS - cells)
        if missing:
            sys.exit(f"paraview_view.py: the reader does not see {sorted(missing)} (docs/output.md lists them)")

    view = CreateView("RenderView")
    view.ViewSize = [1200, 800]
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 1

    spheres = Show(block(reader, "particles"), view)
    spheres.SetRepresentationType("Point Gaussian")
    spheres.ScaleByArray = 1
    spheres.SetScaleArray = ["POINTS", "radius"]
    spheres.UseScaleFunction = 0  # the radius itself, m
    spheres.GaussianRadius = 1.0
    spheres.ShaderPreset = "Sphere"
    ColorBy(spheres, ("POINTS", "tag"))
    tags = GetColorTransferFunction("tag")
    tags.ApplyPreset("Set1", True)
    tags.RescaleTransferFunction(0.0, 2.0)

    bonds = Show(block(reader, "all_bonds"), view)
    bonds.SetRepresentationType("Wireframe")
    ColorBy(bonds, ("CELLS", "break_time"))
    bt = GetColorTransferFunction("break_time")
    bt.ApplyPreset("Inferno (matplotlib)", True)
    bt.RescaleTransferFunction(-1e-9, max(times[-1], 1e-9))
    bt.UseBelowRangeColor = 1
    bt.BelowRangeColor = [0.7, 0.7, 0.7]  # intact bonds (break time -1)
    bonds.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(bt, view)
    bar.Title = "bond break time (s); grey: intact"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    view.ViewTime = times[0]
    Render(view)  # the first render resets the camera to what is shown: the stem
    view.ResetCamera()
    view.CameraPosition = [c + 0.6 * d for c, d in zip(view.CameraFocalPoint, (0.4, -1.0, 0.5))]  # oblique
    view.ResetCamera()

    for name in names:  # the cutter and the bench's parts (a lab run has none)
        if name in ("particles", "bonds", "all_bonds"):
            continue
        part = Show(block(reader, name), view)
        part.Opacity = 0.25 if name == "cutter" else 0.1
    written = []
    for k, t in enumerate(times):
        view.ViewTime = t
        Render(view)
        path = os.path.join(out, f"snapshot_{k:03d}.png")
        SaveScreenshot(path, view, ImageResolution=[1200, 800])
        written.append(path)
    print(f"wrote {len(written)} PNGs in {out}/ (t = {times[0]:.4g} .. {times[-1]:.4g} s)")


if __name__ == "__main__":
    main()
