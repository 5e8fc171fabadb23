"""The checker's table of encodings (gpuanim.manifest.ENCODINGS) against the baker's
(Runtime/Core/MapEncoding.cs): two implementations on purpose, held to the same facts."""
import re

from gpuanim.manifest import ENCODINGS, NORMAL_ENCODINGS, PRECISIONS
from gpuanim.shaders import REPO_ROOT

ENTRY = re.compile(r'new MapEncoding\("([\w-]+)", StreamKind\.(\w+), "(\w+)", (null|"\w+"), TextureFormatName\.(\w+), '
                   r'new\[\] \{ ([^}]*) \}, (\d+), (true|false)\)')


def csharp_encodings():
    text = (REPO_ROOT / "Runtime" / "Core" / "MapEncoding.cs").read_text()
    table = text[text.index("public static readonly MapEncoding[] All"):]
    return ENTRY.findall(table[:table.index("};")])


def test_the_checker_knows_every_encoding_of_the_baker_with_the_same_facts():
    entries = csharp_encodings()
    assert len(entries) == len(ENCODINGS) >= 5
    for (name, stream, token, keyword, texture_format, suffixes, _levels, filterable), (key, ours) in zip(entries, ENCODINGS.items()):
        assert name == key, "the two tables list the encodings in the same order"
        assert ours.stream == stream.lower(), name
        assert ours.token == token, name
        assert ours.keyword == (None if keyword == "null" else keyword.strip('"')), name
        assert ours.texture_format == texture_format, name
        assert ours.files == len(re.findall(r'"[^"]*"', suffixes)), name
        assert ours.filterable == (filterable == "true"), name
    assert PRECISIONS == ("rgb24", "rgb24-axis", "rgb24x2", "half") and NORMAL_ENCODINGS == ("oct24",)


def test_the_precision_keywords_are_the_shaders():
    """Every position keyword of the table is on the precision line of every pass of every shader."""
    for path in sorted((REPO_ROOT / "Shaders").glob("*.shader")):
        lines = [l for l in path.read_text().splitlines() if "_PRECISION_RGB24 " in l]
        assert lines, path.name
        for line in lines:
            assert line.split()[2:] == [ENCODINGS[p].keyword for p in PRECISIONS], (path.name, line)
