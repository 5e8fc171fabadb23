"""Every C# example of the docs compiles against the package and the Unity API stubs.

Each ```csharp block of README.md, Documentation~ (every language) and Samples~ becomes
the body of a method of a MonoBehaviour that has a `material` (Material) and a `data`
(GPUAnimData) to work on; its `using` lines move to the top of the file. `#line`
directives make mcs report an error at the doc's own file and line. Needs the assemblies
.ci/build compiles (skips, saying so, without them).
"""
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from conftest import doc_files

ROOT = Path(__file__).resolve().parents[3]
BUILD = ROOT / ".build"
ASSEMBLIES = ["UnityEngine.dll", "UnityEditor.dll", "GPUAnimBaker.Core.dll",
              "GPUAnimBaker.Runtime.dll", "GPUAnimBaker.Editor.dll"]
BLOCK = re.compile(r"^```csharp\n(.*?)^```", re.M | re.S)
USING = re.compile(r"^\s*using [\w.]+;\s*$")
HEADER = ("using System;\nusing UnityEngine;\nusing GPUAnimBaker;\nusing GPUAnimBaker.Editor;\n")


def snippets(path: Path):
    """(first line number, code) of each csharp block in a markdown file."""
    text = path.read_text(encoding="utf-8")
    for match in BLOCK.finditer(text):
        yield text.count("\n", 0, match.start(1)) + 1, match.group(1)


def program(blocks) -> str:
    """One C# file holding every block as a method body, with #line pointing at the docs."""
    usings, classes = set(), []
    for index, (path, line, code) in enumerate(blocks):
        body = []
        for offset, text in enumerate(code.splitlines()):
            if USING.match(text):
                usings.add(text.strip())
                body.append("")
            else:
                body.append(text)
        rel = path.relative_to(ROOT).as_posix()
        classes.append(f"public class Snippet{index} : MonoBehaviour\n{{\n"
                       f"    Material material; GPUAnimData data;\n    void Run()\n    {{\n"
                       f'#line {line} "{rel}"\n' + "\n".join(body) + "\n#line default\n    }\n}\n")
    return HEADER + "".join(sorted(usings - set(HEADER.splitlines()))) + \
        "\nnamespace DocSnippets\n{\n" + "".join(classes) + "}\n"


def compile_csharp(source: str, tmp_path: Path) -> subprocess.CompletedProcess:
    path = tmp_path / "Snippets.cs"
    path.write_text(source, encoding="utf-8")
    refs = [f"-r:{BUILD / name}" for name in ASSEMBLIES]
    return subprocess.run(["mcs", "-target:library", "-nowarn:168,219,414,649,169",
                           f"-out:{tmp_path / 'Snippets.dll'}", *refs, str(path)],
                          capture_output=True, text=True)


needs_build = pytest.mark.skipif(
    shutil.which("mcs") is None or not all((BUILD / n).is_file() for n in ASSEMBLIES),
    reason="mcs or the assemblies of .ci/build are missing: run bash .ci/build")


def test_the_docs_have_csharp_examples():
    blocks = [b for p in doc_files() for b in snippets(p)]
    assert len(blocks) >= 3, "the player, scripting and afterimage pages show C#"


@needs_build
def test_every_csharp_example_compiles(tmp_path):
    blocks = [(p, line, code) for p in doc_files() for line, code in snippets(p)]
    result = compile_csharp(program(blocks), tmp_path)
    assert result.returncode == 0, "a C# example in the docs does not compile:\n" + result.stdout + result.stderr


@needs_build
def test_a_wrong_example_fails_at_its_doc_line(tmp_path):
    doc = ROOT / "Documentation~" / "player.md"
    bad = [(doc, 40, "var player = GetComponent<GPUAnimPlayer>();\nplayer.Jump();\n")]
    result = compile_csharp(program(bad), tmp_path)
    assert result.returncode != 0
    assert "Documentation~/player.md(41" in result.stdout + result.stderr
