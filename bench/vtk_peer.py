#!/usr/bin/env python3
"""VTK as a measured peer of the ray caster (bench/render_rows.cpp, docs/benchmarks.md).

Renders a NIfTI volume the way a VTK user would on a CPU, with the geometry, transfer function
and image size the bench gives on the command line, and prints one JSON object on the last line
of stdout (anything VTK prints goes before it or to stderr):

  {"vtk_version": "9.1.0",
   "dvr": {"seconds": …, "first_frame_seconds": …, "time_to_draw": …},
   "iso": {"seconds": …, "extract_seconds": …, "frame_seconds": …, "second_frame_seconds": …,
           "triangles": …}}

or {"skipped": "<why>"} when VTK cannot be imported. Run it under `xvfb-run -a` (the render
windows are off-screen, but Mesa's GLX still needs a display).

DVR: vtkFixedPointVolumeRayCastMapper, trilinear, shading on, the given sample distance in
world units, the given number of threads; one untimed frame first (it computes and quantises
the per-voxel normals), then one timed frame. Isosurface: vtkFlyingEdges3D with normals,
extraction timed on a second run, then the first frame of the mesh through Mesa's software
OpenGL, multisampling off.
"""
import argparse
import json
import sys
import time


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("volume", help="a NIfTI file (.nii or .nii.gz)")
    p.add_argument("--origin", required=True, help="X,Y,Z: the world position of sample (0, 0, 0)")
    p.add_argument("--spacing", type=float, required=True, help="the sample spacing (world units)")
    p.add_argument("--position", required=True, help="X,Y,Z: the eye")
    p.add_argument("--focal", required=True, help="X,Y,Z: the point looked at")
    p.add_argument("--up", required=True, help="X,Y,Z: the view's up vector")
    p.add_argument("--fov", type=float, required=True, help="vertical field of view, degrees")
    p.add_argument("--size", type=int, default=512, help="image side in pixels")
    p.add_argument("--sample-distance", type=float, required=True, help="the DVR step, world units")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--transfer", required=True,
                   help="value:grey:opacity,…: the control points (opacity per unit world distance)")
    p.add_argument("--iso", type=float, required=True)
    p.add_argument("--shading", default="0.12,0.75,0.35,40",
                   help="ambient,diffuse,specular,shininess (as the library's Shading)")
    p.add_argument("--color", default="0.9,0.88,0.82", help="the isosurface's colour")
    p.add_argument("--modes", default="dvr,iso")
    p.add_argument("--dvr-image", help="write the DVR frame as PNG")
    p.add_argument("--iso-image", help="write the isosurface frame as PNG")
    return p.parse_args()


def triple(text):
    v = [float(x) for x in text.split(",")]
    if len(v) != 3:
        raise SystemExit("expected X,Y,Z, got " + text)
    return v


def window(size, renderer):
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    w = vtkRenderWindow()
    w.SetOffScreenRendering(1)
    w.SetMultiSamples(0)
    w.SetSize(size, size)
    w.AddRenderer(renderer)
    return w


def set_camera(renderer, a):
    cam = renderer.GetActiveCamera()
    cam.SetPosition(*triple(a.position))
    cam.SetFocalPoint(*triple(a.focal))
    cam.SetViewUp(*triple(a.up))
    cam.SetViewAngle(a.fov)
    cam.OrthogonalizeViewUp()
    # Clipping planes that hold the whole volume: VTK would otherwise reset them on the first
    # frame from the props' bounds, which is the same here but not guaranteed.
    renderer.ResetCameraClippingRange()


def write_png(w, path):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    grab = vtkWindowToImageFilter()
    grab.SetInput(w)
    grab.ReadFrontBufferOff()
    grab.Update()
    out = vtkPNGWriter()
    out.SetFileName(path)
    out.SetInputConnection(grab.GetOutputPort())
    out.Write()


def shade(prop, shading):
    """The library's Blinn-Phong weights (ambient, diffuse, specular, shininess) on a VTK property."""
    ambient, diffuse, specular, shininess = shading
    prop.SetAmbient(ambient)
    prop.SetDiffuse(diffuse)
    prop.SetSpecular(specular)
    prop.SetSpecularPower(shininess)


def scene(a, vtkRenderer, add):
    """A black renderer holding one prop (add(renderer) adds it), in its window, with the
    bench's camera."""
    ren = vtkRenderer()
    ren.SetBackground(0.0, 0.0, 0.0)
    add(ren)
    w = window(a.size, ren)
    set_camera(ren, a)
    return w


def two_frames(w):
    """Seconds of two successive frames: the first does the once-only work (VTK's normals and
    buffers, a mesh's upload), the second is a frame as a user sees it again."""
    times = []
    for _ in range(2):
        start = time.perf_counter()
        w.Render()
        times.append(time.perf_counter() - start)
    return times


def main():
    a = parse_args()
    try:
        import vtkmodules
        from vtkmodules.vtkCommonCore import vtkMultiThreader, vtkVersion
        from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
        from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
        from vtkmodules.vtkIOImage import vtkNIFTIImageReader
        from vtkmodules.vtkImagingCore import vtkImageChangeInformation
        from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                                 vtkRenderer, vtkVolume, vtkVolumeProperty)
        from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (registers the OpenGL render window)
        import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    except ImportError as e:
        print(json.dumps({"skipped": "VTK cannot be imported: " + str(e)}))
        return 0

    vtkMultiThreader.SetGlobalMaximumNumberOfThreads(a.threads)
    reader = vtkNIFTIImageReader()
    reader.SetFileName(a.volume)
    # The bench's world coordinates: sample (i, j, k) at origin + spacing·(i, j, k), as the
    # library's Volume has them, so that one camera serves both.
    place = vtkImageChangeInformation()
    place.SetInputConnection(reader.GetOutputPort())
    place.SetOutputOrigin(*triple(a.origin))
    place.SetOutputSpacing(a.spacing, a.spacing, a.spacing)
    place.Update()
    image = place.GetOutput()
    shading = [float(x) for x in a.shading.split(",")]
    result = {"vtk_version": vtkVersion.GetVTKVersion(), "dims": list(image.GetDimensions())}
    modes = a.modes.split(",")

    if "dvr" in modes:
        opacity = vtkPiecewiseFunction()
        color = vtkColorTransferFunction()
        for point in a.transfer.split(","):
            value, grey, alpha = [float(x) for x in point.split(":")]
            opacity.AddPoint(value, alpha)
            color.AddRGBPoint(value, grey, grey, grey)
        prop = vtkVolumeProperty()
        prop.SetScalarOpacity(opacity)
        prop.SetColor(color)
        prop.SetScalarOpacityUnitDistance(1.0)  # opacity per unit world distance, as given
        prop.SetInterpolationTypeToLinear()
        prop.ShadeOn()
        shade(prop, shading)
        mapper = vtkFixedPointVolumeRayCastMapper()
        mapper.SetInputData(image)
        mapper.SetNumberOfThreads(a.threads)
        mapper.AutoAdjustSampleDistancesOff()  # a fixed step and full resolution, frame after frame
        mapper.LockSampleDistanceToInputSpacingOff()
        mapper.SetSampleDistance(a.sample_distance)
        mapper.SetImageSampleDistance(1.0)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        w = scene(a, vtkRenderer, lambda ren: ren.AddVolume(volume))
        # The first frame computes and quantises the normals and allocates its buffers.
        first, seconds = two_frames(w)
        result["dvr"] = {"seconds": seconds, "first_frame_seconds": first, "time_to_draw": mapper.GetTimeToDraw()}
        if a.dvr_image:
            write_png(w, a.dvr_image)
        w.Finalize()

    if "iso" in modes:
        surface = vtkFlyingEdges3D()
        surface.SetInputData(image)
        surface.SetValue(0, a.iso)
        surface.ComputeNormalsOn()
        surface.Update()  # untimed: the first run allocates
        surface.Modified()
        start = time.perf_counter()
        surface.Update()
        extract = time.perf_counter() - start
        mesh = surface.GetOutput()
        pmapper = vtkPolyDataMapper()
        pmapper.SetInputData(mesh)
        pmapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(pmapper)
        actor.GetProperty().SetColor(*triple(a.color))
        shade(actor.GetProperty(), shading)
        w = scene(a, vtkRenderer, lambda ren: ren.AddActor(actor))
        # The first frame that shows the mesh: its upload and its rasterisation.
        frame, second = two_frames(w)
        result["iso"] = {"seconds": extract + frame, "extract_seconds": extract, "frame_seconds": frame,
                         "second_frame_seconds": second, "triangles": mesh.GetNumberOfCells()}
        if a.iso_image:
            write_png(w, a.iso_image)
        w.Finalize()

    sys.stdout.flush()
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
