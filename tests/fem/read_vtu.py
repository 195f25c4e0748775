#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Reads a fem.vtu with VTK's own XML reader and prints what it found, so the C++ test can check
# that ParaView's reader accepts the file: "cells N points M type T fields a,b,c max_vm V".
import sys

import vtk

reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
grid = reader.GetOutput()
pd = grid.GetPointData()
names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()))
vm = pd.GetArray("von_mises").GetRange()[1]
print("cells %d points %d type %d fields %s max_vm %.9g" % (
    grid.GetNumberOfCells(), grid.GetNumberOfPoints(), grid.GetCellType(0), ",".join(names), vm))
