#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Reads every frame of silt runs with VTK 9's own reader (vtkXMLUnstructuredGridReader).

Usage: read_frames.py RUN_DIR...   (each the --out folder of one water_dam_break run, the runs
                                    alike but for --frame-encoding)

For each run: every frame listed in frames.pvd opens, with as many points and VTK_VERTEX cells
as summary.json has particles, every point array one tuple per point, and as many particles of
kind 0 (fluid) as summary.json's fluid_particles; at frame 0 (the hydrostatic start) the fluid's
pressure is rho_0 g (2 L - z) to 1e-6 of its largest value. Then every frame's arrays must be
equal across the runs: each encoding holds the same numbers. Exit code 4 (ctest's skip) when
Python's vtk module is missing (Debian: python3-vtk9), 1 on any failure.
"""
import json
import os
import re
import sys

try:
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError:
    print("SKIPPED: no vtk module for /usr/bin/python3 (Debian: apt-get install python3-vtk9)")
    sys.exit(4)

VTK_VERTEX = 1
RHO_0, G = 1000.0, 9.81  # water_dam_break's Tait water and gravity


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def read_frame(path):
    """The frame's point count, cell types and point arrays (name -> list of tuples)."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        fail(f"{path}: VTK reports error code {reader.GetErrorCode()}")
    grid = reader.GetOutput()
    types = [grid.GetCellType(k) for k in range(grid.GetNumberOfCells())]
    data = grid.GetPointData()
    arrays = {}
    for k in range(data.GetNumberOfArrays()):
        array = data.GetArray(k)
        arrays[array.GetName()] = [array.GetTuple(i) for i in range(array.GetNumberOfTuples())]
    points = grid.GetPoints()
    arrays["Points"] = [points.GetPoint(i) for i in range(grid.GetNumberOfPoints())]
    return grid.GetNumberOfPoints(), types, arrays


def check_run(run):
    """Checks one run's frames; returns them (file name -> arrays)."""
    summary = json.load(open(os.path.join(run, "summary.json")))
    particles, fluid = summary["particles"], summary["fluid_particles"]
    pvd = open(os.path.join(run, "frames.pvd")).read()
    files = re.findall(r'file="([^"]+)"', pvd)
    if not files:
        fail(f"{run}/frames.pvd lists no frames")
    frames = {}
    for k, name in enumerate(files):
        path = os.path.join(run, name)
        count, types, arrays = read_frame(path)
        if count != particles or types != [VTK_VERTEX] * particles:
            fail(f"{path}: {count} points, {len(types)} cells; summary.json has {particles}")
        for array, values in arrays.items():
            if len(values) != particles:
                fail(f"{path}: array {array} has {len(values)} tuples for {particles} points")
        kinds = [int(v[0]) for v in arrays["kind"]]
        if kinds.count(0) != fluid:
            fail(f"{path}: {kinds.count(0)} fluid particles, summary.json has {fluid}")
        if k == 0:
            height = 2 * summary["column_width_m"]
            expected = [RHO_0 * G * (height - z) for (_, z, _), kind in
                        zip(arrays["Points"], kinds) if kind == 0]
            pressure = [p[0] for p, kind in zip(arrays["pressure"], kinds) if kind == 0]
            scale = max(expected)
            worst = max(abs(p - e) for p, e in zip(pressure, expected)) / scale
            if worst > 1e-6:
                fail(f"{path}: frame 0's fluid pressure is off hydrostatics by {worst:.3g} of "
                     f"its largest value {scale:.6g} Pa")
        frames[name] = arrays
    print(f"{run}: {len(files)} frames of {particles} points read by VTK")
    return frames


def main():
    if len(sys.argv) < 2:
        fail("usage: read_frames.py RUN_DIR...")
    runs = [check_run(run) for run in sys.argv[1:]]
    for run, frames in zip(sys.argv[2:], runs[1:]):
        if frames.keys() != runs[0].keys():
            fail(f"{run} has other frames than {sys.argv[1]}")
        for name, arrays in frames.items():
            for array, values in arrays.items():
                if values != runs[0][name].get(array):
                    fail(f"{run}/{name}: array {array} differs from {sys.argv[1]}'s")
    print(f"the same values in every encoding ({len(runs)} runs)")


if __name__ == "__main__":
    main()
