#!/bin/sh
# A stand-in for `xvfb-run -a python3 bench/vtk_peer.py` in the bench.peer test
# (check_peer.cmake): prints what VTK and Mesa might, then the peer's JSON line; with
# `skipped` as its first argument, the line vtk_peer.py prints when VTK cannot be imported.
echo "Warning: In vtkOpenGLRenderWindow.cxx, line 1: a warning VTK might print"
echo "{not JSON"
if [ "$1" = skipped ]; then
  echo '{"skipped": "VTK cannot be imported: No module named vtkmodules"}'
  exit 0
fi
echo '{"vtk_version": "9.1.0", "dims": [181, 217, 181], "dvr": {"seconds": 0.25, "first_frame_seconds": 1.5, "time_to_draw": 0.24}, "iso": {"seconds": 0.75, "extract_seconds": 0.125, "frame_seconds": 0.625, "second_frame_seconds": 0.5, "triangles": 1932166}}'
echo "a line after the result"
