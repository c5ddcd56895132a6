"""Run with pvpython: opens a .vtu that certimesh wrote, prints what ParaView sees as JSON
(cell count, the CellData arrays and their ranges) and, given a second argument, renders the
mesh coloured by its per-tetrahedron minimum dihedral angle to that PNG, offscreen.

    pvpython --force-offscreen-rendering paraview_check.py MESH.vtu [SHOT.png]
"""
import json
import sys

from paraview.simple import (Clip, ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar,
                             ResetCamera, SaveScreenshot, Show, XMLUnstructuredGridReader)

path = sys.argv[1]
reader = XMLUnstructuredGridReader(FileName=[path])
reader.UpdatePipeline()
info = reader.GetDataInformation()
arrays = {}
cell_info = info.GetCellDataInformation()
for i in range(cell_info.GetNumberOfArrays()):
    a = cell_info.GetArrayInformation(i)
    arrays[a.GetName()] = list(a.GetComponentRange(0))
print(json.dumps({"cells": info.GetNumberOfCells(), "points": info.GetNumberOfPoints(), "cell_arrays": arrays}))

if len(sys.argv) > 2:
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [1000, 750]
    view.OrientationAxesVisibility = 0
    # Cut away the front half so the interior tetrahedra show too.
    clip = Clip(Input=reader)
    clip.ClipType = "Plane"
    clip.ClipType.Normal = [0.0, -1.0, 0.0]
    clip.Crinkleclip = 1
    display = Show(clip, view)
    display.SetRepresentationType("Surface With Edges")
    ColorBy(display, ("CELLS", "min_dihedral_deg"))
    lut = GetColorTransferFunction("min_dihedral_deg")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "min dihedral (deg)"
    bar.ComponentTitle = ""
    view.CameraPosition = [2.2, -3.2, 1.8]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    ResetCamera(view)
    SaveScreenshot(sys.argv[2], view, ImageResolution=[1000, 750])
