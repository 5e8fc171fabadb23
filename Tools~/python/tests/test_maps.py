"""Map files: PNG and .npy reading, texel order, and damaged files."""

import zlib

import numpy as np
import pytest
from PIL import Image

from gpuanim import BundleError
from gpuanim.manifest import MapSet
from gpuanim.maps import load_map_set

RGB24 = MapSet("M", width=5, height=4, texture_format="RGB24", files=("m.png",))
HALF = MapSet("M", width=5, height=4, texture_format="RGBAHalf", files=("m.npy",))


@pytest.fixture
def texels(rng):
    return rng.integers(0, 256, (4, 5, 3), dtype=np.uint8)


def test_png_rows_flip_to_texel_order(tmp_path, texels):
    Image.fromarray(texels, "RGB").save(tmp_path / "m.png")  # texels[0] = top PNG row
    (loaded,) = load_map_set(tmp_path, RGB24)
    assert loaded.dtype == np.uint8 and loaded.shape == (4, 5, 3)
    assert np.array_equal(loaded[0], texels[3])  # texel row 0 is the bottom row
    assert np.array_equal(loaded, texels[::-1])


def test_png_alpha_is_ignored(tmp_path, texels):
    alpha = np.full((4, 5, 1), 7, np.uint8)
    Image.fromarray(np.concatenate([texels, alpha], axis=2), "RGBA").save(tmp_path / "m.png")
    (loaded,) = load_map_set(tmp_path, RGB24)
    assert np.array_equal(loaded, texels[::-1])


@pytest.mark.parametrize("mode, expected", [
    ("L", "8-bit greyscale PNG"), ("P", "8-bit palette PNG"), ("I;16", "16-bit greyscale"),
])
def test_png_kind_rejected(tmp_path, texels, mode, expected):
    image = Image.fromarray(texels, "RGB")
    image = image.convert(mode) if mode != "I;16" else Image.new("I;16", (5, 4))
    image.save(tmp_path / "m.png")
    with pytest.raises(BundleError, match=expected + ".*must be 8-bit RGB or RGBA"):
        load_map_set(tmp_path, RGB24)


def test_png_wrong_size(tmp_path, texels):
    Image.fromarray(texels[:, :4], "RGB").save(tmp_path / "m.png")
    with pytest.raises(BundleError, match="is 4x4 texels, but manifest.json says .* 5x4"):
        load_map_set(tmp_path, RGB24)


def test_missing_file(tmp_path):
    with pytest.raises(BundleError, match="map file of \"M\" is missing") as info:
        load_map_set(tmp_path, RGB24)
    assert info.value.path == tmp_path / "m.png"


def test_not_a_png(tmp_path):
    (tmp_path / "m.png").write_bytes(b"GIF89a" + bytes(40))
    with pytest.raises(BundleError, match="not a PNG file"):
        load_map_set(tmp_path, RGB24)


def test_truncated_png(tmp_path, texels):
    Image.fromarray(texels, "RGB").save(tmp_path / "m.png")
    data = (tmp_path / "m.png").read_bytes()
    (tmp_path / "m.png").write_bytes(data[:len(data) - 20])
    with pytest.raises(BundleError, match="damaged or truncated") as info:
        load_map_set(tmp_path, RGB24)
    assert info.value.path == tmp_path / "m.png"


def test_corrupt_png_caught_even_when_pixels_decode(tmp_path):
    # A changed texel in a well-formed zlib stream: only the chunk CRC tells.
    Image.new("RGB", (5, 4)).save(tmp_path / "m.png")
    data = (tmp_path / "m.png").read_bytes()
    start = data.index(b"IDAT") - 4
    length = int.from_bytes(data[start:start + 4], "big")
    stale_crc = data[start + 8 + length:start + 12 + length]
    stream = bytearray(zlib.decompress(data[start + 8:start + 8 + length]))
    stream[3] ^= 0x01
    packed = zlib.compress(bytes(stream))
    idat = len(packed).to_bytes(4, "big") + b"IDAT" + packed + stale_crc
    (tmp_path / "m.png").write_bytes(data[:start] + idat + data[start + 12 + length:])
    with Image.open(tmp_path / "m.png") as image:
        image.load()  # Pillow's own load() does not notice
    with pytest.raises(BundleError, match="damaged or truncated"):
        load_map_set(tmp_path, RGB24)


def test_npy_is_texel_order(tmp_path, rng):
    values = rng.normal(size=(4, 5, 4)).astype("<f2")
    np.save(tmp_path / "m.npy", values)
    (loaded,) = load_map_set(tmp_path, HALF)
    assert loaded.dtype == np.float16 and np.array_equal(loaded, values)


@pytest.mark.parametrize("values, expected", [
    (np.zeros((4, 5, 4), np.float32), "little-endian float16"),
    (np.zeros((4, 5, 4), ">f2"), "little-endian float16"),
    (np.zeros((4, 5, 3), np.float16), r"shape \(4, 5, 3\)"),
    (np.zeros((5, 4, 4), np.float16), "is 4x5 texels"),
])
def test_npy_rejected(tmp_path, values, expected):
    np.save(tmp_path / "m.npy", values)
    with pytest.raises(BundleError, match=expected):
        load_map_set(tmp_path, HALF)


def test_npy_corrupt(tmp_path):
    np.save(tmp_path / "m.npy", np.zeros((4, 5, 4), np.float16))
    data = (tmp_path / "m.npy").read_bytes()
    (tmp_path / "m.npy").write_bytes(data[:100])
    with pytest.raises(BundleError, match="not a readable .npy file"):
        load_map_set(tmp_path, HALF)


def test_map_that_is_a_folder(tmp_path):
    (tmp_path / "m.png").mkdir()
    with pytest.raises(BundleError, match="map file of \"M\" is a folder, not a file") as info:
        load_map_set(tmp_path, RGB24)
    assert info.value.path == tmp_path / "m.png"


def test_palette_wording(tmp_path, texels):
    Image.fromarray(texels, "RGB").convert("P").save(tmp_path / "m.png")
    with pytest.raises(BundleError, match="is an 8-bit palette PNG"):
        load_map_set(tmp_path, RGB24)


@pytest.fixture
def fake(bundle):
    return bundle("rgb24", "atlas")


def test_map_linked_out_of_the_bundle(fake, tmp_path):
    from gpuanim.manifest import load_manifest
    from gpuanim.maps import load_maps
    path = next(fake.path.glob("*.png"))
    outside = tmp_path / "outside.png"
    path.rename(outside)
    path.symlink_to(outside)
    with pytest.raises(BundleError) as info:
        load_maps(load_manifest(fake.path))
    assert info.value.path == path
    assert info.value.message.startswith(
        f'maps[0].files[0] "{path.name}" leads out of the bundle folder through a link '
        f"(to {outside})")


def test_map_in_a_folder_linked_out_of_the_bundle(fake, tmp_path):
    from gpuanim.manifest import load_manifest
    from gpuanim.maps import load_maps
    path = next(fake.path.glob("*.png"))
    (tmp_path / "shared").mkdir()
    path.rename(tmp_path / "shared" / path.name)
    (fake.path / "maps").symlink_to(tmp_path / "shared", target_is_directory=True)
    fake.edit_manifest(lambda d: d["maps"][0].update(files=[f"maps/{path.name}"]))
    with pytest.raises(BundleError, match=r'maps\[0\].files\[0\] "maps/.*" leads out of the '
                                          "bundle folder"):
        load_maps(load_manifest(fake.path))


def test_map_linked_inside_the_bundle_is_fine(fake):
    from gpuanim.manifest import load_manifest
    from gpuanim.maps import load_maps
    path = next(fake.path.glob("*.png"))
    (fake.path / "maps").mkdir()
    path.rename(fake.path / "maps" / "real.png")
    path.symlink_to("maps/real.png")
    (loaded,) = load_maps(load_manifest(fake.path))[0]
    assert loaded.shape == (8, 37, 3)


def test_link_loop(fake):
    from gpuanim.manifest import load_manifest
    from gpuanim.maps import load_maps
    path = next(fake.path.glob("*.png"))
    path.unlink()
    path.symlink_to(path.name)
    with pytest.raises(BundleError, match="its links cannot be followed") as info:
        load_maps(load_manifest(fake.path))
    assert info.value.path == path
