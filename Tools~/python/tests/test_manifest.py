"""manifest.json loading: the model, and every kind of malformed manifest."""

import numpy as np
import pytest

from gpuanim import BundleError
from gpuanim.manifest import load_manifest


def test_load_fields(bundle):
    fake = bundle("rgb24x2", "atlas", max_width=16)
    m = load_manifest(fake.path)
    assert (m.name, m.precision, m.layout, m.vertex_count) == ("Test", "rgb24x2", "atlas", 37)
    assert m.folder == fake.path and m.path == fake.manifest_path
    assert [c.name for c in m.clips] == ["Walk", "Run"]
    assert [(c.first_row, c.rows_per_frame, c.frames) for c in m.clips] == [(0, 3, 5), (15, 3, 3)]
    assert (m.maps[0].width, m.maps[0].height, len(m.maps[0].files)) == (13, 24, 2)
    assert load_manifest(fake.manifest_path) == m  # the manifest file works as well


def test_numbers_are_float32(bundle):
    fake = bundle("rgb24-axis")
    fake.edit_manifest(lambda d: d["samplerParams"].update(offset=[0.1, 0.2, 0.3]))
    offset = load_manifest(fake.path).offset
    assert offset == tuple(float(np.float32(v)) for v in (0.1, 0.2, 0.3))


def _set(*keys, value):
    def edit(d):
        for k in keys[:-1]:
            d = d[k]
        d[keys[-1]] = value
    return edit


def _delete(*keys):
    def edit(d):
        for k in keys[:-1]:
            d = d[k]
        del d[keys[-1]]
    return edit


MALFORMED = {
    "wrong format": (_set("format", value="gltf"), "gpuanim-bundle"),
    "unknown version": (_set("formatVersion", value=2), "formatVersion 2"),
    "version as string": (_set("formatVersion", value="1"), "must be an integer"),
    "missing vertexCount": (_delete("vertexCount"), "missing field \"vertexCount\""),
    "vertexCount zero": (_set("vertexCount", value=0), "\"vertexCount\" is 0"),
    "vertexCount bool": (_set("vertexCount", value=True), "must be an integer"),
    "unknown precision": (_set("precision", value="rgb48"), "rgb24, rgb24-axis, rgb24x2, half"),
    "unknown layout": (_set("layout", value="grid"), "per-clip, atlas"),
    "missing name": (_delete("name"), "missing field \"name\""),
    "offset of 2": (_set("samplerParams", "offset", value=[0, 0]), "array of 3 numbers"),
    "scale NaN": (_set("samplerParams", "scale", value=[float("nan")] * 3), "finite"),
    "negative scale": (_set("samplerParams", "scale", value=[-1, -1, -1]), "negative"),
    "rgb24 unequal scale": (_set("samplerParams", "scale", value=[1, 2, 3]), "rgb24-axis"),
    "bounds inverted": (_set("bounds", "min", value=[99, 99, 99]), "bounds.min is above"),
    "maps not array": (_set("maps", value={}), "\"maps\" is an object"),
    "unknown textureFormat": (_set("maps", 0, "textureFormat", value="DXT1"), "RGB24, RGBAHalf"),
    "textureFormat vs precision": (_set("maps", 0, "textureFormat", value="RGBAHalf"),
                                   "stores RGB24 maps"),
    "two files for rgb24": (_set("maps", 0, "files", value=["a.png", "b.png"]),
                            "1 file name(s)"),
    "map width too big": (_set("maps", 0, "width", value=20000), "1..16384"),
    "clip map out of range": (_set("clips", 1, "map", value=5), "map 5 does not exist"),
    "clip loop not bool": (_set("clips", 0, "loop", value=1), "true or false"),
    "clip length zero": (_set("clips", 0, "length", value=0), "must be > 0"),
    "clip frames missing": (_delete("clips", 0, "frames"), "clips[0].frames"),
    "duplicate clip": (_set("clips", 1, "name", value="Walk"), "used twice"),
    "rows beyond height": (_set("clips", 0, "frames", value=6), "go beyond map"),
    "first row per-clip": (_set("clips", 0, "firstRow", value=1), "go beyond map"),
    "too narrow": (_set("maps", 0, "width", value=10), "cannot hold 37 vertices"),
    "missing settings": (_delete("settings"), "missing field \"settings\""),
}


@pytest.mark.parametrize("edit, expected", MALFORMED.values(), ids=MALFORMED.keys())
def test_malformed_manifest(bundle, edit, expected):
    fake = bundle("rgb24")
    fake.edit_manifest(edit)
    with pytest.raises(BundleError) as info:
        load_manifest(fake.path)
    assert info.value.path == fake.manifest_path
    assert expected in info.value.message
    assert str(info.value).startswith(str(fake.manifest_path) + ": ")


def test_rgb24x2_needs_two_files(bundle):
    fake = bundle("rgb24x2")
    fake.edit_manifest(lambda d: d["maps"][0]["files"].pop())
    with pytest.raises(BundleError, match=r"2 file name\(s\) for precision rgb24x2"):
        load_manifest(fake.path)


def test_half_sampler_params_fixed(bundle):
    fake = bundle("half")
    fake.edit_manifest(_set("samplerParams", "scale", value=[2, 2, 2]))
    with pytest.raises(BundleError, match=r"offset \[0,0,0\] and scale \[1,1,1\]"):
        load_manifest(fake.path)


def test_atlas_must_stack(bundle):
    fake = bundle("rgb24", "atlas")
    fake.edit_manifest(_set("clips", 1, "firstRow", value=4))
    with pytest.raises(BundleError, match="firstRow must be 5, not 4"):
        load_manifest(fake.path)


def test_atlas_height_must_match(bundle):
    fake = bundle("rgb24", "atlas")
    fake.edit_manifest(_set("maps", 0, "height", value=7))
    with pytest.raises(BundleError, match="go beyond map"):
        load_manifest(fake.path)
    fake.edit_manifest(_set("maps", 0, "height", value=9))
    with pytest.raises(BundleError, match="9 rows high; its clips take 8"):
        load_manifest(fake.path)


@pytest.mark.parametrize("text, expected", [
    ("{\"format\": ", "not valid JSON (line 1"),
    ("[1, 2]", "must be a JSON object"),
    ("", "not valid JSON"),
])
def test_not_a_manifest(tmp_path, text, expected):
    (tmp_path / "manifest.json").write_text(text)
    with pytest.raises(BundleError, match=expected.replace("(", r"\(")):
        load_manifest(tmp_path)


def test_missing_manifest(tmp_path):
    with pytest.raises(BundleError, match="no manifest.json here") as info:
        load_manifest(tmp_path)
    assert info.value.path == tmp_path / "manifest.json"


PATHS = {
    "map up and out": (_set("maps", 0, "files", value=["../../etc/passwd"]),
                       'maps[0].files[0] is "../../etc/passwd", which goes up out of the bundle '
                       'folder ("..")'),
    "map up inside a path": (_set("maps", 0, "files", value=["maps/../../x.png"]),
                             'maps[0].files[0] is "maps/../../x.png", which goes up out'),
    "map absolute": (_set("maps", 0, "files", value=["/etc/passwd"]),
                     'maps[0].files[0] is "/etc/passwd", an absolute path'),
    "map drive letter": (_set("maps", 0, "files", value=["C:/maps/a.png"]),
                         'maps[0].files[0] is "C:/maps/a.png", an absolute path'),
    "map backslash": (_set("maps", 0, "files", value=["maps\\a.png"]),
                      'maps[0].files[0] is "maps\\\\a.png", which holds a backslash'),
    "reference up and out": (_set("clips", 1, "reference", value="../../../../etc"),
                             'clips[1].reference is "../../../../etc", which goes up out of the '
                             'bundle folder'),
    "reference absolute": (_set("clips", 1, "reference", value="/tmp"),
                           'clips[1].reference is "/tmp", an absolute path; paths in the '
                           "manifest are relative to the bundle folder and stay inside it"),
    "reference with NUL": (_set("clips", 0, "reference", value="reference/Walk\0x"),
                           'clips[0].reference is "reference/Walk\\u0000x", which holds a NUL'),
    "reference UNC": (_set("clips", 0, "reference", value="\\\\server\\share"),
                      'clips[0].reference is "\\\\\\\\server\\\\share", an absolute path'),
}


@pytest.mark.parametrize("edit, expected", PATHS.values(), ids=PATHS.keys())
def test_paths_stay_in_the_bundle(bundle, edit, expected):
    fake = bundle("rgb24")
    fake.edit_manifest(edit)
    with pytest.raises(BundleError) as info:
        load_manifest(fake.path)
    assert info.value.path == fake.manifest_path
    assert info.value.message.startswith(expected), info.value.message


def test_dots_inside_names_are_fine(bundle):
    fake = bundle("rgb24")
    fake.edit_manifest(_set("clips", 0, "reference", value="./reference/Walk"))
    assert load_manifest(fake.path).clips[0].reference == "./reference/Walk"


def test_deeply_nested_manifest(tmp_path):
    (tmp_path / "manifest.json").write_text("[" * 100000 + "]" * 100000)
    with pytest.raises(BundleError, match="nested too deeply to be a bundle manifest") as info:
        load_manifest(tmp_path)
    assert info.value.path == tmp_path / "manifest.json"


def test_a_map_given_as_the_bundle(bundle):
    fake = bundle("rgb24")
    png = next(fake.path.glob("*.png"))
    with pytest.raises(BundleError) as info:
        load_manifest(png)
    assert info.value.path == png
    assert info.value.message.startswith("is a file, not a bundle; pass a bundle folder")


def test_manifest_that_is_a_folder(tmp_path):
    (tmp_path / "manifest.json").mkdir()
    with pytest.raises(BundleError, match="is a folder, not a file"):
        load_manifest(tmp_path)


def test_integer_of_thousands_of_digits(bundle):
    fake = bundle("rgb24")
    fake.manifest_path.write_text(fake.manifest_path.read_text().replace(
        '"vertexCount": 37', '"vertexCount": ' + "7" * 5000))
    with pytest.raises(BundleError, match="cannot be read as a manifest .*Exceeds the limit"):
        load_manifest(fake.path)
