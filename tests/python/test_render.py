"""Rendering to NumPy and PNG (when the extension has the render component): the C++ renderer's
picture of one scene, pixel for pixel, and bad input."""
import os
import subprocess

import numpy as np
import pytest

import conga

pytestmark = pytest.mark.skipif(not conga.has_render, reason="built without conga::render")
# Mesa's software rasteriser, as the C++ render tests use it (set before the first context).
os.environ.setdefault("GALLIUM_DRIVER", "llvmpipe")


@pytest.fixture(scope="module")
def renderer():
    try:
        return conga.Renderer()
    except conga.RenderContextError as e:  # no OSMesa/EGL driver at run time
        pytest.skip(str(e))


def scene_of(rig):
    """The scene of reference.cpp's render_reference()."""
    q = conga.plate_grasp_configuration(rig)
    scene = conga.Scene()
    scene.add_rig(rig, q)
    scene.add_point([0.45, 0.0, 1.4])
    scene.add_circle([0.45, 0.0, 1.15], [0.0, 0.0, 1.0], 0.3)
    scene.add_sphere([0.3, 0.3, 1.5], 0.1)
    return scene


def test_same_pixels_as_the_cpp_renderer(renderer, rig, reference_program, tmp_path):
    png = tmp_path / "cpp.png"
    subprocess.run([reference_program, "--render", str(png)], check=True,
                   env=dict(os.environ), capture_output=True)
    expected = conga.read_png(png)
    camera = conga.Camera.preset(conga.CameraPreset.three_quarter)
    image = renderer.render(scene_of(rig), camera, 160, 120)
    assert image.shape == (120, 160, 4) and image.dtype == np.uint8
    assert image.flags.c_contiguous and image.flags.owndata is False
    assert np.array_equal(image, expected)
    rgb = renderer.render(scene_of(rig), camera, 160, 120, channels=3)
    assert rgb.shape == (120, 160, 3) and np.array_equal(rgb, expected[:, :, :3])
    # Not a blank picture: the arms and the table cover a good part of it.
    background = image[0, 0]
    assert np.mean(np.any(image != background, axis=2)) > 0.2


def test_png_round_trip(tmp_path):
    rgba = np.random.default_rng(1).integers(0, 256, (7, 5, 4), dtype=np.uint8)
    conga.write_png(rgba, tmp_path / "a.png")
    assert np.array_equal(conga.read_png(tmp_path / "a.png"), rgba)
    rgb = rgba[:, :, :3].copy()
    conga.write_png(rgb, str(tmp_path / "b.png"))
    back = conga.read_png(tmp_path / "b.png")
    assert np.array_equal(back[:, :, :3], rgb) and np.all(back[:, :, 3] == 255)


def test_render_bad_input(renderer, rig, tmp_path):
    camera = conga.Camera()
    scene = conga.Scene()
    with pytest.raises(ValueError):
        renderer.render(scene, camera, 0, 10)
    with pytest.raises(ValueError, match="channels"):
        renderer.render(scene, camera, 10, 10, channels=2)
    camera.vertical_fov_deg = 0.0
    with pytest.raises(ValueError):
        renderer.render(scene, camera, 10, 10)
    with pytest.raises(TypeError):
        conga.write_png(np.zeros((4, 4, 4)), tmp_path / "f.png")  # float64, not uint8
    with pytest.raises(ValueError, match="3\\) or"):
        conga.write_png(np.zeros((4, 4, 2), dtype=np.uint8), tmp_path / "g.png")
    with pytest.raises(TypeError):
        conga.write_png(np.zeros((4, 8, 4), dtype=np.uint8)[:, ::2], tmp_path / "h.png")
    with pytest.raises(conga.RenderError):
        conga.write_png(np.zeros((4, 4, 4), dtype=np.uint8), tmp_path / "missing" / "x.png")
    with pytest.raises(conga.RenderError):
        conga.read_png(tmp_path / "nothing.png")
    # Bad objects are skipped with a warning, never drawn.
    scene.add_point([np.nan, 0.0, 0.0])
    scene.add_sphere([0.0, 0.0, 0.0], -1.0)
    scene.add_point([0.0, 0.0, 1.0], color=(2.0, 0.0, 0.0))
    assert len(scene.warnings) == 3 and scene.shape_count == 0
    with pytest.raises(ValueError, match="colour"):
        scene.add_point([0.0, 0.0, 1.0], color=(1.0, 0.0))
    with pytest.raises(ValueError, match="expected a point"):
        scene.add(conga.Motor().to_multivector() if hasattr(conga.Motor(), "to_multivector")
                  else conga.Multivector(np.ones(32)))
    with pytest.raises(ValueError, match="14 values"):
        scene.add_rig(rig, np.zeros(13))
    scene.add(conga.point([0.1, 0.2, 0.3]))
    scene.add(conga.line_through([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]))
    scene.add_frame(conga.Motor())
    scene.add_robot(rig.arm1, conga.franka_panda_home())
    assert scene.shape_count > 10
