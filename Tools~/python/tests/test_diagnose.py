"""Deliberately broken bundles: each fails, with the right diagnosis and no other."""

import numpy as np
import pytest

import breakers
from bundle_factory import make_bundle, random_clips
from gpuanim.check import check_bundle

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
     "sampler-params-small": lambda: breakers.wrong_scale(fake, 0.995)}[kind]()
    return fake


KINDS = {"vertex-order": "vertex-order", "half-frame": "half-frame", "clipped": "clipped",
         "srgb": "srgb", "srgb-back": "srgb", "half-texel": "half-texel",
         "half-texel-rows": "half-texel", "half-texel-both": "half-texel",
         "sampler-params": "sampler-params", "sampler-params-small": "sampler-params"}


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
