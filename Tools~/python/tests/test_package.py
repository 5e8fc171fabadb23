"""The Unity package as Unity sees it: package.json, assembly definitions and .meta files."""
import importlib.util
import json
import os
import re

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


def load_metas():
    spec = importlib.util.spec_from_file_location("metas", os.path.join(ROOT, "Tools~", "metas.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


metas = load_metas()


def read_json(*path):
    with open(os.path.join(ROOT, *path), encoding="utf-8") as f:
        return json.load(f)


def test_package_json_has_what_the_package_manager_needs():
    package = read_json("package.json")
    assert re.fullmatch(r"com\.[a-z0-9-]+(\.[a-z0-9-]+)+", package["name"])
    assert re.fullmatch(r"\d+\.\d+\.\d+", package["version"])
    assert package["unity"] == "2019.4"
    for key in ("displayName", "description", "keywords", "author", "license"):
        assert package[key], key


def test_versions_agree():
    version = read_json("package.json")["version"]
    with open(os.path.join(ROOT, "Runtime", "Core", "BakeInput.cs"), encoding="utf-8") as f:
        assert 'Value = "%s"' % version in f.read()
    with open(os.path.join(ROOT, "CHANGELOG.md"), encoding="utf-8") as f:
        assert "## [%s] - " % version in f.read()
    with open(os.path.join(ROOT, "Tools~", "python", "pyproject.toml"), encoding="utf-8") as f:
        assert 'version = "%s"' % version in f.read()


def test_required_files_and_folders_exist():
    for name in ("README.md", "CHANGELOG.md", "LICENSE.md", "Editor", "Runtime", "Shaders", "Tests",
                 "Documentation~", "Samples~"):
        assert os.path.exists(os.path.join(ROOT, name)), name


def test_core_assembly_is_engine_free_and_referenced_by_runtime_and_editor():
    core = read_json("Runtime", "Core", "GPUAnimBaker.Core.asmdef")
    assert core["name"] == "GPUAnimBaker.Core" and core["noEngineReferences"] is True
    runtime = read_json("Runtime", "GPUAnimBaker.Runtime.asmdef")
    editor = read_json("Editor", "GPUAnimBaker.Editor.asmdef")
    assert "GPUAnimBaker.Core" in runtime["references"]
    assert "GPUAnimBaker.Core" in editor["references"] and "GPUAnimBaker.Runtime" in editor["references"]
    assert editor["includePlatforms"] == ["Editor"]


@pytest.mark.parametrize("path", [("Tests", "Core", "GPUAnimBaker.Core.Tests.asmdef"),
                                  ("Tests", "Editor", "GPUAnimBaker.Editor.Tests.asmdef")])
def test_test_assemblies_only_build_with_the_test_framework(path):
    asmdef = read_json(*path)
    assert asmdef["name"] == os.path.splitext(path[-1])[0]
    assert asmdef["defineConstraints"] == ["UNITY_INCLUDE_TESTS"]
    assert asmdef["autoReferenced"] is False
    assert asmdef["overrideReferences"] is True and "nunit.framework.dll" in asmdef["precompiledReferences"]
    assert "UnityEngine.TestRunner" in asmdef["references"]


def test_core_sources_use_no_engine_namespace():
    for folder, _, files in os.walk(os.path.join(ROOT, "Runtime", "Core")):
        for name in files:
            if name.endswith(".cs"):
                with open(os.path.join(folder, name), encoding="utf-8") as f:
                    assert "using Unity" not in f.read(), name


def test_every_imported_file_has_a_valid_unique_meta():
    assert metas.problems(ROOT) == []


def write(path, text=""):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def meta(guid, folder=False):
    return "fileFormatVersion: 2\nguid: %s\n%s" % (guid, "folderAsset: yes\n" if folder else "")


@pytest.fixture
def tree(tmp_path):
    write(tmp_path / "Runtime.meta", meta("a" * 32, folder=True))
    write(tmp_path / "Runtime" / "A.cs", "class A {}")
    write(tmp_path / "Runtime" / "A.cs.meta", meta("b" * 32))
    write(tmp_path / "Tools~" / "x.py")  # ignored by Unity: needs no .meta
    write(tmp_path / ".ci" / "run")
    return tmp_path


def test_meta_check_passes_a_clean_tree(tree):
    assert metas.problems(str(tree)) == []


def test_meta_check_fails_on_a_missing_meta(tree):
    write(tree / "Runtime" / "B.cs", "class B {}")
    assert [p for p in metas.problems(str(tree)) if "B.cs: no .meta" in p]


def test_meta_check_fails_on_a_duplicate_guid(tree):
    write(tree / "Runtime" / "B.cs", "class B {}")
    write(tree / "Runtime" / "B.cs.meta", meta("b" * 32))
    assert [p for p in metas.problems(str(tree)) if "also used by" in p]


@pytest.mark.parametrize("text", ["guid: %s\n" % ("c" * 32), "fileFormatVersion: 2\nguid: XYZ\n", ""])
def test_meta_check_fails_on_a_malformed_meta(tree, text):
    write(tree / "Runtime" / "A.cs.meta", text)
    assert [p for p in metas.problems(str(tree)) if "malformed" in p]


def test_meta_check_fails_on_an_orphan_meta_and_a_folder_meta_without_folder_asset(tree):
    write(tree / "Runtime" / "Gone.cs.meta", meta("d" * 32))
    write(tree / "Runtime.meta", meta("a" * 32))
    found = metas.problems(str(tree))
    assert [p for p in found if "Gone.cs.meta: .meta of nothing" in p]
    assert [p for p in found if "folderAsset" in p]


def test_fix_writes_missing_metas_with_fresh_guids(tree):
    write(tree / "Runtime" / "B.cs", "class B {}")
    write(tree / "Shaders" / "X.shader", "Shader \"X\" {}")
    assert metas.main(["--fix", "--root", str(tree)]) == 0
    assert metas.problems(str(tree)) == []
    with open(tree / "Shaders.meta", encoding="utf-8") as f:
        assert "folderAsset: yes" in f.read()


def test_samples_are_declared_and_complete():
    package = read_json("package.json")
    samples = package["samples"]
    assert samples, "package.json declares no sample"
    declared = set()
    for sample in samples:
        assert sample["displayName"] and sample["description"], sample
        folder = os.path.join(ROOT, *sample["path"].split("/"))
        assert sample["path"].startswith("Samples~/") and os.path.isdir(folder), sample["path"]
        declared.add(sample["path"])
        sources = []
        for sub, _, files in os.walk(folder):
            sources += [os.path.join(sub, f) for f in files if f.endswith(".cs")]
        asmdefs = [f for _, _, files in os.walk(folder) for f in files if f.endswith(".asmdef")]
        assert not sources or asmdefs, f"{sample['path']}: C# without an assembly definition"
        # A menu path the description names is a MenuItem of the sample.
        match = re.search(r"Tools > [^.]+?(?= builds)", sample["description"])
        if match:
            menu = match.group(0).replace(" > ", "/")
            text = "".join(open(p, encoding="utf-8").read() for p in sources)
            assert f'"{menu}"' in text, f"{sample['path']}: no MenuItem {menu}"
    on_disk = {"Samples~/" + d for d in os.listdir(os.path.join(ROOT, "Samples~"))
               if os.path.isdir(os.path.join(ROOT, "Samples~", d))}
    assert on_disk == declared, "every sample folder is declared in package.json, and only those"


def test_sample_asmdef_is_editor_only_and_references_the_package():
    asmdef = read_json("Samples~", "Demo", "Editor", "GPUAnimBaker.Samples.Demo.Editor.asmdef")
    assert asmdef["includePlatforms"] == ["Editor"]
    assert set(asmdef["references"]) == {"GPUAnimBaker.Core", "GPUAnimBaker.Runtime", "GPUAnimBaker.Editor"}


def test_meta_check_covers_the_contents_of_samples(tree):
    write(tree / "Samples~" / "Demo" / "Editor" / "Demo.cs")  # the sample folder itself needs no .meta
    found = metas.problems(str(tree))
    assert [p for p in found if p.startswith(os.path.join("Samples~", "Demo", "Editor") + ":")], found
    assert [p for p in found if "Demo.cs: no .meta" in p], found
    assert not [p for p in found if p.startswith(os.path.join("Samples~", "Demo") + ":")], found
