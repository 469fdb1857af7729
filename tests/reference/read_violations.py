#!/usr/bin/python3
"""Reads `nhmd check --violations` files with meshio and with VTK's own readers (python3-vtk9)
and prints one JSON object per file, so that the test (violations_file_test.cpp) asserts what
ParaView's readers and meshio see:

    {"file": F,
     "meshio": {"ok": true, "cells": {"vertex": 3, ...}, "cell_data": {"role": [...], ...},
                "field_data": {"oracle.validity": 0, ...}, "points": N}  or {"ok": false, "error": "..."},
     "vtk": {"ok": true, "cells": N, "types": [1, 12, ...], "cell_data": {...}, "field_data": {...},
             "points": N}  or {"ok": false, "error": "..."}, or null where vtk is not installed}

VTK's readers print errors instead of raising: a read counts as failed when the reader's error
code is set or an error was sent to the output window. Run with /usr/bin/python3 (the python
that has meshio and vtk). Usage: read_violations.py FILE...
"""
import json
import sys

import meshio

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError:
    vtk = None


def read_meshio(path):
    try:
        m = meshio.read(path)
    except Exception as e:  # noqa: BLE001 - any failure is the finding
        return {"ok": False, "error": f"{type(e).__name__}: {e}"}
    cells = {}
    for block in m.cells:
        cells[block.type] = cells.get(block.type, 0) + len(block.data)
    cell_data = {k: [int(x) for arr in v for x in arr] for k, v in m.cell_data.items()}
    field_data = {k: int(v.ravel()[0]) for k, v in m.field_data.items()}
    return {"ok": True, "cells": cells, "cell_data": cell_data, "field_data": field_data, "points": len(m.points)}


class Errors(vtk.vtkOutputWindow if vtk else object):
    def __init__(self):
        self.messages = []

    def DisplayText(self, text):  # noqa: N802 - VTK's name
        self.messages.append(text)

    DisplayErrorText = DisplayText
    DisplayWarningText = DisplayText


def read_vtk(path):
    if vtk is None:
        return None
    errors = Errors()
    vtk.vtkOutputWindow.SetInstance(errors)
    reader = vtk.vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtk.vtkUnstructuredGridReader()
    if not path.endswith(".vtu"):
        reader.ReadAllScalarsOn()
        reader.ReadAllFieldsOn()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if reader.GetErrorCode() != 0 or errors.messages or grid is None:
        return {"ok": False, "error": " ".join(errors.messages) or f"error code {reader.GetErrorCode()}"}

    def arrays(data):
        out = {}
        for i in range(data.GetNumberOfArrays()):
            a = data.GetArray(i)
            if a is not None:
                out[a.GetName()] = [int(x) for x in vtk_to_numpy(a).ravel()]
        return out

    types = [grid.GetCellType(i) for i in range(grid.GetNumberOfCells())]
    return {"ok": True, "cells": grid.GetNumberOfCells(), "types": types, "points": grid.GetNumberOfPoints(),
            "cell_data": arrays(grid.GetCellData()),
            "field_data": {k: v[0] for k, v in arrays(grid.GetFieldData()).items()}}


for f in sys.argv[1:]:
    print(json.dumps({"file": f, "meshio": read_meshio(f), "vtk": read_vtk(f)}))
