"""Vertex-stage cost of every shader variant beside an AnimMapBaker-style baseline.

For the vertex stage of each pipeline's forward pass and each combination of play mode,
display mode and precision, prints the texture fetches in the stage (SPIR-V image-sample
instructions: every branch counted, so the point-pair path and the one-fetch hardware-blend
path both appear) and the SPIR-V instruction count after `spirv-opt -O`, and the same for
the baseline (RGBAHalf, one fetch, no remap, no blending). A benchmark: it prints figures
and asserts nothing.

Usage::

    .venv/bin/python "Tools~/Bench/bench_shaders.py"
"""
import itertools
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "Tools~" / "python"))

from gpuanim.play import DISPLAY_KEYWORDS, PLAY_KEYWORDS, PRECISION_KEYWORDS  # noqa: E402
from gpuanim.shaders import SHADER_FILES, STUB_INCLUDES, Compiler, parse_shader  # noqa: E402

BASELINE = ROOT / "Tools~" / "shaders" / "baseline" / "AnimMapBakerStyle.hlsl"


def measure(spirv: bytes, work: Path):
    """(image samples, instructions) of a SPIR-V module, after spirv-opt -O."""
    raw, opt = work / "in.spv", work / "opt.spv"
    raw.write_bytes(spirv)
    subprocess.run(["spirv-opt", "-O", str(raw), "-o", str(opt)], check=True)
    text = subprocess.run(["spirv-dis", "--raw-id", str(opt)], check=True, capture_output=True, text=True).stdout
    body = [line.split("=")[-1].split()[0] for line in text.splitlines()
            if line.strip() and not line.lstrip().startswith(";")]
    ops = Counter(body)
    samples = sum(n for op, n in ops.items() if op.startswith("OpImageSample") or op == "OpImageFetch")
    return samples, len(body)


def main():
    work = Path(tempfile.mkdtemp(prefix="gpuanim-bench-shaders-"))
    compiler = Compiler(work / "compiler")
    out = work / "baseline.spv"
    subprocess.run(["glslangValidator", "-D", "-V", "-S", "vert", "-e", "vert", "--hlsl-dx9-compatible",
                    "-I" + str(STUB_INCLUDES), str(BASELINE), "-o", str(out)], check=True, capture_output=True)
    base_samples, base_ops = measure(out.read_bytes(), work)
    print("vertex stage of the forward pass; baseline (AnimMapBaker way): %d fetch, %d SPIR-V instructions"
          % (base_samples, base_ops))
    print("%-8s %-9s %-16s %-10s %8s %13s %9s" % ("pipeline", "play", "display", "precision", "fetches",
                                                 "instructions", "x base"))
    for pipeline, path in SHADER_FILES.items():
        shader_pass = parse_shader(path).pass_named("Unlit")
        for play, display, precision in itertools.product(PLAY_KEYWORDS, DISPLAY_KEYWORDS, PRECISION_KEYWORDS):
            keywords = [PLAY_KEYWORDS[play], DISPLAY_KEYWORDS[display], PRECISION_KEYWORDS[precision]]
            samples, ops = measure(compiler.spirv(shader_pass, "vert", keywords), work)
            print("%-8s %-9s %-16s %-10s %8d %13d %9.2f" % (pipeline, play, display, precision, samples, ops,
                                                           ops / base_ops))
    print("fetches per vertex executed: rgb24 and rgb24-axis 1 (hardware blend, one row per frame) or 2;"
          " rgb24x2 4; half 2; twice that only while a cross-fade runs; the baseline 1 (and no frame blending)")


if __name__ == "__main__":
    main()
