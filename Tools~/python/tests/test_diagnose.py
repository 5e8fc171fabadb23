"""Deliberately broken bundles: each fails, with the right diagnosis and no other."""

import numpy as np
import pytest

import breakers
from bundle_factory import make_bundle, random_clips
from gpuanim import BundleError
from gpuanim.check import check_bundle
from gpuanim.clipdata import BundleData, ClipData
from gpuanim.decode import texel_address, to_units
from gpuanim.manifest import load_manifest
from gpuanim.maps import load_maps
from gpuanim.reference import load_reference

BYTE_PRECISIONS = ["rgb24", "rgb24-axis", "rgb24x2"]


def _broken(kind, tmp_path, rng, precision):
    """A bundle with one fault, by name."""
    clips = random_clips(rng)
    if kind == "vertex-order":
        return breakers.shuffled_vertices(tmp_path / kind, clips, rng, precision)
    if kind == "half-frame":
        return breakers.half_frame(tmp_path / kind, clips, precision, layout="atlas")
    if kind == "clipped":
        return breakers.clipped(tmp_path / kind, clips, precision)
    fake = make_bundle(tmp_path / kind, clips, precision, layout="atlas", max_width=16)
    {"srgb": lambda: breakers.srgb_map(fake),
     "srgb-back": lambda: breakers.srgb_map(fake, "to-srgb"),
     "half-texel": lambda: breakers.half_texel(fake, dx=1),
     "half-texel-rows": lambda: breakers.half_texel(fake, dx=0, dy=-1),
     "half-texel-both": lambda: breakers.half_texel(fake, dx=1, dy=1),
     "sampler-params": lambda: breakers.wrong_scale(fake, 1.01),
     "sampler-params-small": lambda: breakers.wrong_scale(fake, 0.995),
     "flipped": lambda: breakers.flipped_map(fake),
     "channels": lambda: breakers.bgr_map(fake)}[kind]()
    return fake


KINDS = {"vertex-order": "vertex-order", "half-frame": "half-frame", "clipped": "clipped",
         "srgb": "srgb", "srgb-back": "srgb", "half-texel": "half-texel",
         "half-texel-rows": "half-texel", "half-texel-both": "half-texel",
         "sampler-params": "sampler-params", "sampler-params-small": "sampler-params",
         "flipped": "flipped", "channels": "channels"}


@pytest.mark.parametrize("precision", BYTE_PRECISIONS)
@pytest.mark.parametrize("kind", KINDS)
def test_broken_bundle_gets_its_diagnosis(tmp_path, rng, kind, precision):
    report = check_bundle(_broken(kind, tmp_path, rng, precision).path)
    assert not report.passed
    for clip in report.clips:
        assert not clip.passed, clip.name
        causes = [(d.cause, d.explained) for d in clip.diagnoses]
        assert causes == [(KINDS[kind], True)], f"{clip.name}: {causes}"
        d = clip.diagnoses[0]
        assert d.within_after >= 0.999 and d.steps_after * 2 <= d.steps_before
    assert list(report.causes()) == [KINDS[kind]]


@pytest.mark.parametrize("kind", ["vertex-order", "half-frame"])
def test_half_precision_diagnoses(tmp_path, rng, kind):
    report = check_bundle(_broken(kind, tmp_path, rng, "half").path)
    assert [[d.cause for d in c.diagnoses] for c in report.clips] == [[kind], [kind]]


def test_swapped_high_and_low_byte_files(tmp_path, rng):
    fake = make_bundle(tmp_path / "b", random_clips(rng), "rgb24x2", layout="atlas")
    breakers.swapped_hi_lo(fake)
    report = check_bundle(fake.path)
    assert [[(d.cause, d.explained) for d in c.diagnoses] for c in report.clips] == [[("hi-lo", True)]] * 2
    assert report.clips[0].diagnoses[0].title == "high and low bytes swapped"


def test_flipped_half_map(tmp_path, rng):
    fake = make_bundle(tmp_path / "b", random_clips(rng), "half", layout="atlas")
    breakers.flipped_map(fake)
    report = check_bundle(fake.path)
    assert [[d.cause for d in c.diagnoses] for c in report.clips] == [["flipped"]] * 2


def test_half_texel_in_a_half_map(tmp_path, rng):
    fake = make_bundle(tmp_path / "b", random_clips(rng), "half", layout="atlas")
    path = next(fake.path.glob("*.npy"))
    texels = np.load(path).astype(np.float64)
    shifted = np.concatenate([texels[:, 1:], texels[:, -1:]], axis=1)  # x + 1, clamped
    np.save(path, (0.5 * (texels + shifted)).astype("<f2"))
    report = check_bundle(fake.path)
    assert [[d.cause for d in c.diagnoses] for c in report.clips] == [["half-texel"]] * 2


def test_evidence_names_the_numbers(tmp_path, rng):
    report = check_bundle(_broken("clipped", tmp_path, rng, "rgb24-axis").path)
    d = report.clips[0].diagnoses[0]
    assert d.evidence["outside"] > 0 and d.evidence["storedAtLimit"] == d.evidence["outside"]
    assert "bounds are too small" in d.text and d.advice.startswith("bake the bounds")
    assert [f.rule for f in report.findings if f.failed] == ["bounds"]
    report = check_bundle(_broken("vertex-order", tmp_path, rng, "rgb24").path)
    d = report.clips[0].diagnoses[0]
    assert d.evidence["sampled"] == 37 and d.evidence["moved"] >= 30  # a few stay put
    report = check_bundle(_broken("sampler-params", tmp_path, rng, "rgb24").path)
    d = report.clips[0].diagnoses[0]
    assert d.evidence["from"] == "bounds"  # the params the bounds give fit exactly
    assert [f.rule for f in report.findings if f.failed] == ["sampler-params"]


def test_good_bundles_have_no_diagnosis(bundle):
    for precision in BYTE_PRECISIONS + ["half"]:
        report = check_bundle(bundle(precision, folder=precision).path)
        assert report.passed and not report.causes()


@pytest.mark.parametrize("precision", ["rgb24", "rgb24-axis"])
def test_a_fault_no_candidate_fits_is_left_unexplained(bundle, precision):
    # One wild reference vertex: nothing but that vertex is wrong, and no fix helps.
    fake = bundle(precision)
    path = fake.path / "reference" / "Walk" / "0003.obj"
    lines = path.read_text().splitlines()
    lines[5] = "v 100 100 100"
    path.write_text("\n".join(lines) + "\n")
    walk = check_bundle(fake.path).clips[0]
    assert not walk.passed and walk.diagnoses == []


def test_noise_on_every_value_is_not_called_a_cause(tmp_path, rng):
    # Maps of other random data: wrong everywhere, but no candidate fix fits.
    clips = random_clips(rng)
    other = random_clips(np.random.default_rng(99))
    report = check_bundle(make_bundle(tmp_path / "b", other, "rgb24", reference=clips).path)
    assert not report.passed and all(c.diagnoses == [] for c in report.clips)


def _whole_map_ideal(m, references, around):
    """The exact encoding of a clip's whole map set, as the diagnoses built it before they
    read only the rows they need: around's frames and the ones beside them, and the end
    frames of the map's other clips."""
    index = around.clip.map
    ideal = np.zeros((m.maps[index].height, m.maps[index].width, 3))
    for clip in (c for c in m.clips if c.map == index):
        last = clip.frames - 1
        if clip.name == around.clip.name:
            frames = np.concatenate([around.frames - 1, around.frames, around.frames + 1])
        else:
            frames = np.array([0, last])
        frames = np.unique(np.clip(frames, 0, last))
        y, x = texel_address(m, clip)
        ideal[y[frames], x[None, :]] = to_units(m, references[clip.name][frames])
    return ideal


@pytest.mark.parametrize("max_width", [2048, 8])
def test_ideal_rows_are_the_whole_map_ideal(tmp_path, rng, max_width):
    fake = make_bundle(tmp_path / "b", random_clips(rng, frames=(7, 4, 5)), "rgb24-axis",
                       layout="atlas", max_width=max_width)
    m = load_manifest(fake.path)
    maps = load_maps(m)
    references = {c.name: load_reference(m, c) for c in m.clips}
    for clip in m.clips:
        data = ClipData(m, maps, clip, references[clip.name])
        for around in (data.part(np.arange(clip.frames)), data.part([0, clip.frames - 1])):
            whole = _whole_map_ideal(m, references, around)
            # Nothing remembered: the other clips' end frames are read from their files.
            rows = np.arange(m.maps[0].height)
            np.testing.assert_array_equal(BundleData(m, maps).ideal_rows(around, rows), whole)
            bundle = BundleData(m, maps)
            for other in m.clips:
                bundle.remember(ClipData(m, maps, other, references[other.name]))
            some = np.unique(np.concatenate([around.address[0].ravel(), [0]]))
            np.testing.assert_array_equal(bundle.ideal_rows(around, some), whole[some])


def test_end_frames_are_copies_and_read_lazily(tmp_path, rng):
    fake = make_bundle(tmp_path / "b", random_clips(rng), "rgb24", layout="atlas")
    m = load_manifest(fake.path)
    maps = load_maps(m)
    walk, run = m.clips
    reference = load_reference(m, walk)
    bundle = BundleData(m, maps)
    bundle.remember(ClipData(m, maps, walk, reference))
    ends = bundle.end_frames(walk)
    assert ends.dtype == np.float32 and not np.shares_memory(ends, reference)
    np.testing.assert_array_equal(ends, reference[[0, -1]])
    # Run is not loaded: its first and last OBJ files are read.
    np.testing.assert_array_equal(bundle.end_frames(run), fake.positions["Run"][[0, -1]])
    # A faulty file, or one that leads out of the bundle, is not read: the check
    # refuses the bundle when it loads the clip.
    last = fake.path / "reference" / "Run" / "0002.obj"
    outside = tmp_path / "outside.obj"
    outside.write_bytes(last.read_bytes())
    last.unlink()
    last.symlink_to(outside)
    assert BundleData(m, maps).end_frames(run) is None
    last.unlink()
    last.write_bytes(outside.read_bytes())
    assert BundleData(m, maps).end_frames(run) is not None
    (fake.path / "reference" / "Run" / "0000.obj").write_text("v 1 2\n")
    assert BundleData(m, maps).end_frames(run) is None


def test_a_fault_in_a_later_clip_still_refuses_the_bundle(tmp_path, rng):
    # Walk fails and its diagnosis reads Run's first frame (the row above Walk's last)
    # before Run is loaded; Run's fault is then reported as the check always did.
    fake = make_bundle(tmp_path / "b", random_clips(rng), "rgb24", layout="atlas")
    breakers.half_texel(fake, dx=0, dy=1)
    assert [c.diagnoses[0].cause for c in check_bundle(fake.path).clips] == ["half-texel"] * 2
    (fake.path / "reference" / "Run" / "0000.obj").write_text("v 1 2\n")
    with pytest.raises(BundleError, match="needs three coordinates") as error:
        check_bundle(fake.path)
    assert error.value.path.name == "0000.obj" and error.value.path.parent.name == "Run"
