"""The docs agree with themselves and with the code they describe.

- every relative link and image of README.md, Documentation~ (every language) and Samples~
  points at a file that exists, and an anchor at a heading of that file;
- every language of the manual has the same pages;
- the afterimage recipe table of each language holds the settings the demo sample uses
  (DemoLayout.Recipes, as gpuanim-demo-frames writes them).
"""
import re
from pathlib import Path

import pytest

from conftest import doc_files
from gpuanim.looks import DISPLAY, write_creature
from gpuanim.play import DISPLAY_KEYWORDS

ROOT = Path(__file__).resolve().parents[3]
MANUAL = ROOT / "Documentation~"
TRANSLATIONS = ["zh-CN"]
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^#{1,6}\s+(.+?)\s*$", re.M)
CODE_BLOCK = re.compile(r"^```.*?^```", re.M | re.S)


def slug(heading: str) -> str:
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"`", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path: Path):
    text = CODE_BLOCK.sub("", path.read_text(encoding="utf-8"))
    return {slug(h) for h in HEADING.findall(text)}


def links(path: Path):
    """(line, target) of each relative link outside code blocks."""
    text = path.read_text(encoding="utf-8")
    text = CODE_BLOCK.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    for match in LINK.finditer(text):
        target = match.group(1)
        if re.match(r"[a-z]+:", target):
            continue
        yield text.count("\n", 0, match.start()) + 1, target


def broken_links(path: Path, root: Path = ROOT):
    found = []
    name = path.relative_to(root)
    for line, target in links(path):
        file, _, anchor = target.partition("#")
        dest = (path.parent / file).resolve() if file else path
        if not dest.exists():
            found.append(f"{name}:{line}: {target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            found.append(f"{name}:{line}: {target}: no heading '#{anchor}'")
    return found


@pytest.mark.parametrize("path", doc_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_links_resolve(path):
    assert broken_links(path) == []


def test_a_broken_link_is_reported(tmp_path):
    (tmp_path / "b.md").write_text("# Bee\n")
    (tmp_path / "a.md").write_text("# Top\n\nSee [b](b.md), [bee](b.md#bee), [top](#top), [gone](#gone),\n"
                                   "[c](c.md), ![pic](images/x.png), [web](https://example.com) and\n"
                                   "```\n[not a link](nowhere.md)\n```\n")
    assert broken_links(tmp_path / "a.md", tmp_path) == [
        "a.md:3: #gone: no heading '#gone'", "a.md:4: c.md: no such file", "a.md:4: images/x.png: no such file"]
    assert slug("Checking a bake with gpuanim-check") == "checking-a-bake-with-gpuanim-check"
    assert slug("Shaders: afterimage copies") == "shaders-afterimage-copies"
    assert slug("快速上手：五步烘焙并播放") == "快速上手五步烘焙并播放"


@pytest.mark.parametrize("language", TRANSLATIONS)
def test_every_page_is_translated(language):
    english = {p.name for p in MANUAL.glob("*.md")}
    translated = {p.name for p in (MANUAL / language).glob("*.md")}
    assert english == translated, f"pages missing in {language}: {sorted(english - translated)}; " \
                                  f"pages only in {language}: {sorted(translated - english)}"


FRAMES_TOOL = ROOT / ".build" / "bin" / "gpuanim-demo-frames"


@pytest.fixture(scope="module")
def sample_recipes(tmp_path_factory):
    """The demo sample's recipes as its own code writes them (gpuanim-demo-frames' creature.json):
    display keyword -> (fade step, anim step, offset)."""
    if not FRAMES_TOOL.is_file():
        pytest.skip(f"{FRAMES_TOOL} is missing: run bash .ci/build")
    creature = write_creature(FRAMES_TOOL, tmp_path_factory.mktemp("recipes"))
    return {DISPLAY_KEYWORDS[DISPLAY[r["displayMode"]]]: (r["fadeStep"], r["animStep"], tuple(r["offsetStep"]))
            for r in creature["recipes"]}


def doc_recipes(path: Path):
    """The recipe table of an afterimages page: display keyword -> (fade, anim step, offset)."""
    rows = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        keyword = re.search(r"`(_DISPLAY_\w+)`", cells[1]) if len(cells) >= 6 else None
        if not keyword:
            continue
        value = lambda cell: 0.0 if cell in ("-", "") else float(cell)
        offset = re.findall(r"-?\d+(?:\.\d+)?", cells[5])
        vector = tuple(float(x) for x in offset) if len(offset) == 3 else (value(cells[5]),) * 3
        rows[keyword.group(1)] = (value(cells[3]), value(cells[4]), vector)
    return rows


def test_sample_recipes_are_read(sample_recipes):
    assert len(sample_recipes) == 6 and sample_recipes["_DISPLAY_TRAIL_SKIP_DRIFT"][2][0] < 0


@pytest.mark.parametrize("page", [MANUAL / "afterimages.md"] + [MANUAL / t / "afterimages.md" for t in TRANSLATIONS],
                         ids=lambda p: str(p.relative_to(ROOT)))
def test_recipe_table_matches_the_sample(page, sample_recipes):
    assert page.is_file(), f"{page.relative_to(ROOT)} is missing"
    assert doc_recipes(page) == sample_recipes


CJK_CHAR = re.compile(r"[\u3400-\u9fff]")


def cjk_line_breaks(text: str):
    """Line numbers where a paragraph breaks between two Chinese characters: Markdown renders
    that soft break as a space, which Chinese text must not have."""
    found, in_code = [], False
    lines = text.split("\n")
    for number, (line, nxt) in enumerate(zip(lines, lines[1:]), 1):
        if line.startswith("```"):
            in_code = not in_code
        if in_code or not line.strip() or not nxt.strip():
            continue
        if CJK_CHAR.match(line.rstrip()[-1]) and CJK_CHAR.match(nxt.strip()[0]):
            found.append(number)
    return found


@pytest.mark.parametrize("path", sorted((MANUAL / "zh-CN").glob("*.md")), ids=lambda p: p.name)
def test_chinese_paragraphs_do_not_break_between_characters(path):
    assert cjk_line_breaks(path.read_text(encoding="utf-8")) == []


def test_a_break_between_chinese_characters_is_found():
    assert cjk_line_breaks("第一行的\n文字\n\n```\n代码\n块\n```\nEnglish\n文字") == [1]
