"""Runs under ParaView's pvpython: opens an XDMF 2 file with ParaView's XDMF reader (the one the GUI picks for
.xdmf2) and saves what ParaView holds - point count, cell count, time, point coordinates, every point and cell array -
to an .npz for the test driver to compare with h5py.
usage: pvpython pv_read_xdmf.py FILE.xdmf2 OUT.npz"""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import XDMFReader
from vtk.util.numpy_support import vtk_to_numpy

path, out = sys.argv[1], sys.argv[2]
reader = XDMFReader(FileNames=[path])
reader.PointArrayStatus = reader.PointArrayStatus.Available  # every attribute the file declares
reader.CellArrayStatus = reader.CellArrayStatus.Available
reader.UpdatePipeline()
data = servermanager.Fetch(reader)
if data.IsA("vtkMultiBlockDataSet"):  # the reader wraps a single grid in a block on some builds
    data = data.GetBlock(0)
pd = data.GetPointData()
arrays = {f"point_{pd.GetArrayName(i)}": vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
cd = data.GetCellData()
arrays.update({f"cell_{cd.GetArrayName(i)}": vtk_to_numpy(cd.GetArray(i)) for i in range(cd.GetNumberOfArrays())})
times = list(reader.TimestepValues) if reader.TimestepValues else []
np.savez(out, n_points=data.GetNumberOfPoints(), n_cells=data.GetNumberOfCells(), class_name=data.GetClassName(),
         times=np.array(times, dtype=float), points=vtk_to_numpy(data.GetPoints().GetData()),
         point_dtypes=np.array([f"{k}:{v.dtype}" for k, v in arrays.items()]), **arrays)
print(f"{path}: {data.GetClassName()}, {data.GetNumberOfPoints()} points, arrays "
      f"{', '.join(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()))}")
