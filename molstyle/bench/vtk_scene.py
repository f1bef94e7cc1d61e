"""The same molecule and view in VTK's vtkMoleculeMapper, offscreen through EGL.

VTK is optional (the `peers` extra); this module imports it only when used. The
camera copies ours frame by frame (eye, focal point, up, vertical field of view,
clipping range), so both renderers fill the same part of the image.

Run it in a process of its own (vtk_worker.py): VTK's EGL context and moderngl's
in one thread corrupt each other's images.
"""
import os

import numpy as np

# the wheel picks its window class at run time; EGL is what works headless here
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")


def _vtk():
    import vtk  # noqa: PLC0415 -- optional dependency
    return vtk


def vtk_molecule(molecule):
    vtk = _vtk()
    from vtk.util.numpy_support import numpy_to_vtk
    result = vtk.vtkMolecule()
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(molecule.positions(0), np.float32), deep=True))
    numbers = numpy_to_vtk(np.asarray(molecule.numbers, np.uint16), deep=True,
                           array_type=vtk.VTK_UNSIGNED_SHORT)
    numbers.SetName("Atomic Numbers")
    result.Initialize(points, numbers, None)
    for (i, j), order in zip(molecule.bonds.tolist(), molecule.bond_orders.tolist()):
        result.AppendBond(int(i), int(j), int(min(max(order, 1), 3)))
    return result


class VtkScene:
    """One vtkRenderWindow drawing one molecule in one representation, with or without SSAO."""

    def __init__(self, molecule, representation, ssao, size, rep_settings, bgcolor, samples=8):
        vtk = _vtk()
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*size)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(*(c / 255.0 for c in bgcolor))
        self.window.AddRenderer(self.renderer)
        self._mapper = vtk.vtkMoleculeMapper()
        self._mapper.SetInputData(vtk_molecule(molecule))
        _configure(self._mapper, representation, rep_settings)
        actor = vtk.vtkActor()
        actor.SetMapper(self._mapper)
        self.renderer.AddActor(actor)
        if ssao:
            self._ssao(vtk, samples)
        # VTK makes its GL context on the first Render; until then its half-made EGL
        # state breaks the other (moderngl) context of this thread
        self.render()

    def _ssao(self, vtk, samples) -> None:
        bounds = np.array(self._mapper.GetBounds()).reshape(3, 2)
        diagonal = float(np.linalg.norm(bounds[:, 1] - bounds[:, 0]))
        passes = vtk.vtkRenderStepsPass()
        ssao = vtk.vtkSSAOPass()
        ssao.SetDelegatePass(passes)
        ssao.SetRadius(0.05 * diagonal)   # VTK's own examples use a few % of the scene size
        ssao.SetBias(0.001 * diagonal)
        ssao.SetKernelSize(samples)       # as many samples as our ssaoPost takes
        ssao.BlurOn()
        self.renderer.SetPass(ssao)
        self._passes = (passes, ssao)     # keep the Python wrappers alive

    def set_camera(self, camera: dict) -> None:
        """Copy our camera (as `camera_fields` gives it) into VTK's."""
        vtk_camera = self.renderer.GetActiveCamera()
        vtk_camera.SetPosition(*camera["eye"])
        vtk_camera.SetFocalPoint(*camera["focal_point"])
        vtk_camera.SetViewUp(*camera["up"])
        vtk_camera.SetViewAngle(camera["view_angle"])
        vtk_camera.SetClippingRange(camera["near"], camera["far"])

    def render(self) -> None:
        self.window.Render()
        self.window.WaitForCompletion()   # glFinish, like our ctx.finish()

    def image(self) -> np.ndarray:
        """(H, W, 3) uint8, top row first (for a look that both framed alike)."""
        vtk = _vtk()
        from vtk.util.numpy_support import vtk_to_numpy
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.ReadFrontBufferOff()
        grab.Update()
        data = grab.GetOutput()
        width, height, _ = data.GetDimensions()
        pixels = vtk_to_numpy(data.GetPointData().GetScalars()).reshape(height, width, -1)
        return np.ascontiguousarray(pixels[::-1, :, :3])

    def coverage(self) -> float:
        """Fraction of pixels the molecule covers (depth nearer than the far plane)."""
        vtk = _vtk()
        from vtk.util.numpy_support import vtk_to_numpy
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToZBuffer()
        grab.ReadFrontBufferOff()
        grab.Update()
        depth = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
        return float(np.mean(depth < 1.0))

    def release(self) -> None:
        self.window.Finalize()


def camera_fields(camera) -> dict:
    """Our Camera as plain numbers: view matrix -> eye, focal point, up; fov; near/far."""
    rotation, translation = camera.view[:3, :3], camera.view[:3, 3]
    eye = -rotation.T @ translation
    forward = rotation.T @ np.array([0.0, 0.0, -1.0])
    up = rotation.T @ np.array([0.0, 1.0, 0.0])
    return {"eye": eye.tolist(), "focal_point": (eye + forward * camera.distance).tolist(),
            "up": up.tolist(), "view_angle": float(2.0 * np.degrees(np.arctan(1.0 / camera.projection[1, 1]))),
            "near": float(camera.near), "far": float(camera.far)}


def _configure(mapper, representation, rep) -> None:
    """VTK's presets, sized like our Representation so the pictures match."""
    if representation == "space-filling":
        mapper.UseVDWSpheresSettings()
        mapper.SetAtomicRadiusScaleFactor(rep.atom_scale)
    else:
        mapper.UseBallAndStickSettings()
        mapper.SetAtomicRadiusTypeToVDWRadius()
        mapper.SetAtomicRadiusScaleFactor(rep.atom_scale)
        mapper.SetBondRadius(rep.bond_radius)
        mapper.UseMultiCylindersForBondsOff()   # ours draws one cylinder per bond
